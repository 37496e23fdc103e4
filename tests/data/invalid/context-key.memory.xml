<?xml version="1.0" encoding="UTF-8"?>
<coachmemory format="2">
  <expert name="pass">
    <record key="pass" success="1" failure="1"/>
    <record key="pass@34>38" success="1" failure="0"/>
    <record key="pass@38" success="1" failure="0"/>
    <record key="pass@0>81" success="1" failure="0"/>
    <record key="dribble@45" success="1" failure="0"/>
  </expert>
  <expert name="goalshot">
    <record key="goalshot@038" success="0.5" failure="2.25"/>
  </expert>
  <expert name="standard">
    <record key="odd@name" success="1" failure="0"/>
  </expert>
</coachmemory>
<!-- expect: 6:5: record key 'pass@38' in expert 'pass': expected 'pass@FROM>TO' with regions 1-80 -->
<!-- expect: 7:5: record key 'pass@0>81' in expert 'pass': expected 'pass@FROM>TO' with regions 1-80 -->
<!-- expect: 8:5: record key 'dribble@45' in expert 'pass': expected 'pass@FROM>TO' with regions 1-80 -->
<!-- expect: 11:5: record key 'goalshot@038' in expert 'goalshot': expected 'goalshot@REGION' with regions 1-80 -->
