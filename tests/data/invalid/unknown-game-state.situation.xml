<?xml version="1.0" encoding="UTF-8"?>
<situation gamestate="free-kick">
  <ball x="-1200" y="650"/>
  <own>
    <robot id="3" x="-1300" y="650"/>
  </own>
</situation>
<!-- expect: 2:1: attribute 'gamestate' on <situation>: unknown game state 'free-kick' (expected one of running, kickoff-ours, kickoff-theirs, direct-free-ours, direct-free-theirs, indirect-free-ours, indirect-free-theirs, penalty-ours, penalty-theirs) -->
