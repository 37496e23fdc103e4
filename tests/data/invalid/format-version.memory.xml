<?xml version="1.0" encoding="UTF-8"?>
<coachmemory format="2">
  <expert name="pass">
    <record key="pass" success="1" failure="1"/>
  </expert>
</coachmemory>
<!-- expect: 2:1: unsupported format '2' (this version reads format 1) -->
