<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="free-kick">
    <variant>
      <ballcarrier role="A" regions="38"/>
      <gamestate is="direct-free-ours"/>
      <gamestate is="indirect-free-ours"/>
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
<!-- expect: 7:7: plan 'free-kick', variant 1: a second gamestate condition; a variant has at most one (list the states in one: is="a b") -->
