<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="broken-reading">
    <variant>
      <ballcarrier role="A" regions="23 24 33" colour="red"/>
      <player role="B" regions="99"/>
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
  <plan name="broken-rules">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
      <player role="B" regions="36 37 46 47"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="C"/>
      </actions>
    </step>
  </plan>
  <plan name="broken-rules">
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
<!-- expect: 5:7: unknown attribute 'colour' on <ballcarrier> (allowed: role, regions) -->
<!-- expect: 6:7: attribute 'regions' on <player>: region 99 is outside 1-80 -->
<!-- expect: 29:9: plan 'broken-rules', step 1: pass to role 'C', which no variant or earlier step binds -->
<!-- expect: 33:3: plan 'broken-rules' is defined twice (plans 2 and 3); plan names must be unique -->
