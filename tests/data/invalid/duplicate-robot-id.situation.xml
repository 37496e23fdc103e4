<?xml version="1.0" encoding="UTF-8"?>
<situation>
  <ball x="-1200" y="650"/>
  <own>
    <robot id="0" x="-4300" y="0"/>
    <robot id="3" region="34"/>
    <robot id="3" region="35"/>
  </own>
  <opponent>
    <robot id="3" x="4300" y="0"/>
  </opponent>
</situation>
<!-- expect: 7:5: own robot id 3 is given twice (first on line 6) -->
