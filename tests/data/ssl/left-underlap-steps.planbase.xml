<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<planbase name="left-underlap steps" format="1">
  <description>The step conditions of plan left-underlap (ssl-offense) as variants, so that `coach applicable` shows on a situation whether a step's conditions hold: plan "step-2" is applicable when step 2's conditions hold, "step-3" when step 3's do.</description>
  <plan name="step-2">
    <description>Step 2 of left-underlap: A on the ball on the left wing, B arrived in region 28, the pass line free.</description>
    <variant>
      <ballcarrier role="A" regions="7 8 17 18"/>
      <player role="B" regions="28"/>
      <passlinefree from="A" to="B"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
  </plan>
  <plan name="step-3">
    <description>Step 3 of left-underlap: B on the ball in region 28.</description>
    <variant>
      <ballcarrier role="B" regions="28"/>
    </variant>
    <step>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
</planbase>
