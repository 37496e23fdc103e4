<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
      <player role="B" regions="36 37 46 47"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="34"/>
      </action>
    </step>
  </plan>
</planbase>
<!-- expect: 11:15: not well-formed XML: opening and ending tag mismatch -->
