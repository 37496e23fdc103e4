<?xml version="1.0" encoding="UTF-8"?>
<opponent name="broken">
  <rule kind="move" success="0.5"/>
  <rule kind="pass" regions="58-60 68-70" success="1.5"/>
  <rule kind="dribble" regions="0" success="0.8"/>
  <rule success="0.5"/>
</opponent>
<!-- expect: 3:3: attribute 'kind' on <rule>: expected dribble, pass or goalshot, got 'move' (a move always succeeds) -->
<!-- expect: 4:3: attribute 'success' on <rule>: 1.5 is outside 0-1 -->
<!-- expect: 5:3: attribute 'regions' on <rule>: region 0 is outside 1-80 -->
<!-- expect: 6:3: missing attribute 'kind' on <rule> -->
