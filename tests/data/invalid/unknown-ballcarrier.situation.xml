<?xml version="1.0" encoding="UTF-8"?>
<situation>
  <ball x="-1200" y="650"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
  </own>
  <ballcarrier id="7"/>
</situation>
<!-- expect: 7:3: ballcarrier id 7 is not one of the own robots -->
