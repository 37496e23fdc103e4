<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
      <player role="B" regions="36 37 46 47"/>
    </variant>
    <variant>
      <ballcarrier role="A" regions="13 14"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="34"/>
        <move role="B" to="47"/>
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
<!-- expect: 14:9: plan 'wing-pass', step 1: move role 'B', which variant 2 does not bind (nor does an earlier step) -->
<!-- expect: 22:9: plan 'wing-pass', step 2: pass to role 'B', which variant 2 does not bind (nor does an earlier step) -->
