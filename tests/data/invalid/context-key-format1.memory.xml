<?xml version="1.0" encoding="UTF-8"?>
<coachmemory format="1">
  <expert name="dribble">
    <record key="dribble" success="2" failure="1"/>
    <record key="dribble@45" success="1" failure="0"/>
  </expert>
  <expert name="pass">
    <record key="pass" success="0.5" failure="1"/>
  </expert>
</coachmemory>
<!-- expect: 5:5: record 'dribble@45' in expert 'dribble' is a context record, which needs <coachmemory format="2"> -->
<!-- expect: 8:5: attribute 'success' on <record>: expected a whole number from 0 to 1000000000000000, got '0.5' -->
