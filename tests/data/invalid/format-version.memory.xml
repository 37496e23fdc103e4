<?xml version="1.0" encoding="UTF-8"?>
<coachmemory format="3">
  <expert name="pass">
    <record key="pass" success="1" failure="1"/>
  </expert>
</coachmemory>
<!-- expect: 2:1: unsupported format '3' (this version reads formats 1 and 2) -->
