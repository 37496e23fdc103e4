<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
      <player role="B" regions="36 37 46 47"/>
    </variant>
    <step>
      <conditions>
        <free role="A"/>
      </conditions>
      <actions>
        <dribble role="A" to="34"/>
      </actions>
    </step>
  </plan>
</planbase>
<!-- expect: 10:9: plan 'wing-pass', step 1 has conditions; the first step has none (the variants are its entry conditions) -->
