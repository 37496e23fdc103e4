<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="free-kick">
    <variant>
      <ballcarrier role="A" regions="38"/>
      <gamestate is=" "/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="39"/>

      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
</planbase>
<!-- expect: 6:7: attribute 'is' on <gamestate>: expected game states, got ' ' -->
