<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
      <player role="B" regions="36 37 46 47"/>
      B is free
    </variant>
    <step>
      <actions>
        <dribble role="A" to="34"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="34"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
  </plan>
</planbase>
<!-- expect: 7:7: unexpected text 'B is free' in <variant> -->
