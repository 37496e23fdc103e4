<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
      <player role="B" regions="36 37 46 47"/>
      <opponents regions="38 39" min="1.5" max="-1"/>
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
<!-- expect: 7:7: attribute 'min' on <opponents>: expected a whole number >= 0, got '1.5' -->
<!-- expect: 7:7: attribute 'max' on <opponents>: expected a whole number >= 0, got '-1' -->
