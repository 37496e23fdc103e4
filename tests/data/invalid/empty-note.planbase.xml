<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
    </variant>
    <step>
      <note>  </note>
      <actions>
        <dribble role="A" to="34"/>
      </actions>
    </step>
  </plan>
</planbase>
<!-- expect: 8:7: <note> is empty; leave it out instead -->
