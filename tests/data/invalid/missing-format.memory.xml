<?xml version="1.0" encoding="UTF-8"?>
<coachmemory>
  <expert name="pass">
    <record key="pass" success="1" failure="1"/>
  </expert>
</coachmemory>
<!-- expect: 2:1: missing attribute 'format' on <coachmemory> -->
