<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<planbase name="Paper Fig. 6" format="1">
  <description>The two example plans of the paper's Fig. 5 with the same variant, so that they are applicable in the same situations. With an empty memory the a-priori probabilities are 1/3 (A) and 2/3 (B); after "B failed at step 1, action 1" 0.43 and 0.57; after "A success" 0.57 and 0.43 (Fig. 6).</description>
  <plan name="A">
    <description>Dribble forward, pass to the striker, striker shoots.</description>
    <variant>
      <ballcarrier role="A" regions="35 36 45 46"/>
      <player role="B" regions="38 39 48 49"/>
      <passlinefree from="A" to="B"/>
    </variant>
    <step>
      <actions>
        <dribble role="A" to="37"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="A" regions="37"/>
        <player role="B" regions="38 39 48 49"/>
      </conditions>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="38 39 48 49"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
  <plan name="B">
    <description>Pass straight to the striker, striker shoots.</description>
    <variant>
      <ballcarrier role="A" regions="35 36 45 46"/>
      <player role="B" regions="38 39 48 49"/>
      <passlinefree from="A" to="B"/>
    </variant>
    <step>
      <actions>
        <pass from="A" to="B"/>
      </actions>
    </step>
    <step>
      <conditions>
        <ballcarrier role="B" regions="38 39 48 49"/>
      </conditions>
      <actions>
        <goalshot role="B"/>
      </actions>
    </step>
  </plan>
</planbase>
