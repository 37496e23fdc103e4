<?xml version="1.0" encoding="UTF-8"?>
<situation>
  <ball x="-1200" y="650"/>
  <own>
    <robot id="0" region="81"/>
    <robot id="-1" region="12"/>
  </own>
</situation>
<!-- expect: 5:5: attribute 'region' on <robot>: region 81 is outside 1-80 -->
<!-- expect: 6:5: attribute 'id' on <robot>: expected a whole number >= 0, got '-1' -->
