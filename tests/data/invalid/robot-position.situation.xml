<?xml version="1.0" encoding="UTF-8"?>
<situation>
  <ball x="-1200" y="650"/>
  <own>
    <robot id="0" x="-4300" y="0" region="12"/>
    <robot id="1"/>
    <robot id="2" x="100"/>
  </own>
</situation>
<!-- expect: 5:5: <robot> gives both x/y and region; give one of them -->
<!-- expect: 6:5: <robot> needs a position: x and y, or region -->
<!-- expect: 7:5: missing attribute 'y' on <robot> -->
