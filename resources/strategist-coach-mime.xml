<?xml version="1.0" encoding="UTF-8"?>
<!-- SPDX-License-Identifier: GPL-3.0-or-later -->
<!-- The documents the Strategist opens (docs/formats.md, sections 2 and 3): a
     double-click on a planbase or a situation opens it in the Strategist. -->
<mime-info xmlns="http://www.freedesktop.org/standards/shared-mime-info">
  <mime-type type="application/x-strategist-planbase+xml">
    <comment>Strategist planbase</comment>
    <sub-class-of type="application/xml"/>
    <generic-icon name="strategist"/>
    <glob pattern="*.planbase.xml" weight="60"/>
    <root-XML namespaceURI="" localName="planbase"/>
  </mime-type>
  <mime-type type="application/x-strategist-situation+xml">
    <comment>Strategist situation</comment>
    <sub-class-of type="application/xml"/>
    <generic-icon name="strategist"/>
    <glob pattern="*.situation.xml" weight="60"/>
    <root-XML namespaceURI="" localName="situation"/>
  </mime-type>
</mime-info>
