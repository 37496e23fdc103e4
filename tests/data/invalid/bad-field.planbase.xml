<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests">
  <field length="0" width="6000" goal-width="wide"/>
  <plan name="wing-pass">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
      <player role="B" regions="36 37 46 47"/>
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
<!-- expect: 3:3: attribute 'length' on <field>: expected a size from 100 to 100000, got 0 -->
<!-- expect: 3:3: attribute 'goal-width' on <field>: expected a number, got 'wide' -->
