<?xml version="1.0" encoding="UTF-8"?>
<opponent name="broken-defence">
  <rule kind="pass" success="0.5"/>
  <defence>
    <robot id="3" behaviour="sweeper"/>
    <robot id="16" behaviour="stand"/>
    <robot id="2" behaviour="zone"/>
    <robot id="4" behaviour="zone" regions="81"/>
    <robot id="5" behaviour="keeper" regions="1-3"/>
    <robot id="6" behaviour="mark" target="20"/>
    <robot id="7" behaviour="stand" speed="1000"/>
    <robot id="8" behaviour="press" speed="0"/>
    <robot id="9" behaviour="mark" colour="red"/>
    <robot id="1" behaviour="keeper"/>
    <robot id="1" behaviour="press"/>
    <assign behaviour="press" count="0"/>
    <assign behaviour="zone" regions="2" distance="100"/>
    <others behaviour="stand"/>
    <others behaviour="stand"/>
    <keeper/>
  </defence>
  <defence/>
</opponent>
<!-- expect: 5:5: attribute 'behaviour' on <robot>: expected keeper, mark, zone, press or stand, got 'sweeper' -->
<!-- expect: 6:5: attribute 'id' on <robot>: expected a whole number from 0 to 15, got '16' -->
<!-- expect: 7:5: missing attribute 'regions' on <robot> -->
<!-- expect: 8:5: attribute 'regions' on <robot>: region 81 is outside 1-80 -->
<!-- expect: 9:5: attribute 'regions' on <robot>: only a zone holds regions (behaviour keeper) -->
<!-- expect: 10:5: attribute 'target' on <robot>: expected a whole number from 0 to 15, got '20' -->
<!-- expect: 11:5: attribute 'speed' on <robot>: a robot that stands does not move (behaviour stand) -->
<!-- expect: 12:5: attribute 'speed' on <robot>: expected a number from 1 to 10000, got '0' -->
<!-- expect: 13:5: unknown attribute 'colour' on <robot> (allowed: id, behaviour, speed, reaction, distance, target, regions) -->
<!-- expect: 15:5: attribute 'id' on <robot>: robot 1 has a behaviour already -->
<!-- expect: 16:5: attribute 'count' on <assign>: expected a whole number from 1 to 16, got '0' -->
<!-- expect: 17:5: attribute 'distance' on <assign>: only keeper, mark and press keep a distance (behaviour zone) -->
<!-- expect: 19:5: a second <others> in <defence>; it may appear only once -->
<!-- expect: 20:5: unknown element <keeper> in <defence> (allowed: robot, assign, others) -->
<!-- expect: 22:3: a second <defence> in <opponent>; it may appear only once -->
