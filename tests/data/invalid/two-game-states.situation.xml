<?xml version="1.0" encoding="UTF-8"?>
<situation gamestate="kickoff-ours running">
  <ball x="-1200" y="650"/>
</situation>
<!-- expect: 2:1: attribute 'gamestate' on <situation>: expected one game state, got 'kickoff-ours running' -->
