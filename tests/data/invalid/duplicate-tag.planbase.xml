<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass" tags="corner left corner">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="34"/>
      </actions>
    </step>
  </plan>
</planbase>
<!-- expect: 3:3: plan 'wing-pass': tag 'corner' appears twice -->
