<?xml version="1.0" encoding="UTF-8"?>
<!DOCTYPE planbase [
  <!ENTITY who "A">
]>
<planbase name="Tests">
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
<!-- expect: 2:1: document type declarations are not allowed -->
