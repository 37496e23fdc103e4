<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!--
  The world of scenario startup of sc-loggen once every camera and the
  geometry have come (from 1.0 s): frozen-chance stretched to Division A.
  Expected with ssl-offense.planbase.xml: 1 applicable plan,
    dribble-and-shoot-left-centre  variant 2  A=5
-->
<situation>
  <field length="12000" width="9000"/>
  <ball x="3566.67" y="2250"/>
  <own>
    <robot id="0" x="-5733.33" y="0"/>
    <robot id="1" x="-3333.33" y="1500"/>
    <robot id="2" x="-3333.33" y="-1500"/>
    <robot id="3" x="-666.667" y="-2250"/>
    <robot id="4" x="4200" y="-562.5"/>
    <robot id="5" x="3466.67" y="2250"/>
  </own>
  <opponent>
    <robot id="0" x="5866.67" y="-450"/>
    <robot id="1" x="-1333.33" y="-3750"/>
    <robot id="2" x="-2666.67" y="3450"/>
    <robot id="3" x="-4000" y="-750"/>
    <robot id="4" x="133.333" y="-3900"/>
    <robot id="5" x="-4800" y="2700"/>
  </opponent>
</situation>
