<?xml version="1.0" encoding="UTF-8"?>
<planbase name="Tests" format="1">
  <plan name="wing-pass">
    <variant>
      <ballcarrier role="A" regions="23 24 33"/>
    </variant>
    <step>
      <note>one</note>
      <note>two</note>
      <actions>
        <dribble role="A" to="34"/>
      </actions>
    </step>
  </plan>
</planbase>
<!-- expect: 9:7: a second <note> in <step>; it may appear only once -->
