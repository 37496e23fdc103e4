<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass">
    <step>
      <actions>
        <dribble role="A" to="34"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="34"/>
        <player role="B" regions="35"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
  </plan>
</planbase>
<!-- expect: 3:3: plan 'wing-pass' has no variant (a plan needs at least one) -->
