<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
      <player role="B" regions="36 37 46 47"/>
    </variant>
  </plan>
</planbase>
<!-- expect: 3:3: plan 'wing-pass' has no step (a plan needs at least one) -->
