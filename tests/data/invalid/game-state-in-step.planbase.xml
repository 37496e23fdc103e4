<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="free-kick">
    <variant>
      <ballcarrier role="A" regions="38"/>
      <gamestate is="direct-free-ours"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="39"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="39"/>
        <gamestate is="running"/>
      </conditions>
      <actions>
        <goalshot role="A"/>
      </actions>
    </step>
  </plan>
</planbase>
<!-- expect: 16:9: plan 'free-kick', step 2: a gamestate condition belongs in a variant (the steps play once the ball is in play) -->
