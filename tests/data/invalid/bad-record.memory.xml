<?xml version="1.0" encoding="UTF-8"?>
<coachmemory format="1">
  <expert name="pass">
    <record key="pass" success="-1" failure="1.5"/>
  </expert>
  <expert name="standard">
    <record key="wing-pass" success="0" failure="1"/>
    <record key="wing-pass" success="2" failure="1"/>
  </expert>
  <expert name="pass"/>
</coachmemory>
<!-- expect: 4:5: attribute 'success' on <record>: expected a whole number from 0 to 1000000000000000, got '-1' -->
<!-- expect: 4:5: attribute 'failure' on <record>: expected a whole number from 0 to 1000000000000000, got '1.5' -->
<!-- expect: 8:5: record 'wing-pass' is given twice in expert 'standard' (first on line 7) -->
<!-- expect: 10:3: expert 'pass' is given twice (first on line 3) -->
