#!/usr/bin/env python3
"""Writes ship.xml: a controllable-pitch variant of the shipped tabular KVLCC2 (config/ships/kvlcc2)
for the CPP tests (docs/tabular_model.md, "Controllable pitch"). Everything is the shipped ship's
except the propeller entry (pitch_control cpp at a constant shaft rate, design P/D 0.721 of the
KVLCC2 propeller, SIMMAN 2008) and an <engine> telegraph table of pitch ratios; to keep the file
small the propeller and rudder tables keep their deep-water column only (T/h = 0: a deep-water
ship) and the hull is the shipped hull.xml by reference. The telegraph pitches are illustrative,
not from a real ship. Run: python3 tests/data/kvlcc2_cpp/generate.py"""
import os
import re

here = os.path.dirname(os.path.abspath(__file__))
src = os.path.join(here, '..', '..', '..', 'config', 'ships', 'kvlcc2', 'ship.xml')
text = open(src).read()

# Deep-water column only: drop every column after T/h=0 in headers and rows of the component tables.
def deep_only(block):
    out = []
    ncols = None
    for line in block.split('\n'):
        if '<col name=' in line and 'T/h=' in line:
            cols = re.findall(r'<col [^>]*/>', line)
            keep = [c for c in cols if 'T/h=' not in c or 'T/h=0"' in c]
            ncols = len(keep)
            line = re.sub(r'(\s*).*', lambda m: m.group(1) + ''.join(keep), line, count=1)
        elif '<row>' in line and ncols:
            cells = line.strip()[5:-6].split(';')
            line = re.match(r'\s*', line).group(0) + '<row>' + ';'.join(cells[:ncols]) + '</row>'
        out.append(line)
    return '\n'.join(out)

body = text.split('<ship ', 1)[1].split('\n', 1)[1]
body = body.replace('<component type="tabular_hull" file="hull.xml"/>',
                    '<component type="tabular_hull" file="../../../config/ships/kvlcc2/hull.xml"/>')
body = deep_only(body)
prop_old = '<coeff name="handedness" type="string" value="right"/>\n  </propeller>'
assert prop_old in body
body = body.replace(prop_old, '''<coeff name="handedness" type="string" value="right"/>
    <coeff name="pitch_control" type="string" value="cpp"/>
    <coeff name="design_pitch_ratio" value="0.721" comment="KVLCC2 propeller P/D at 0.7 R (SIMMAN 2008): the pitch of the CT_star table"/>
    <coeff name="shaft_rps" unit="rpm" value="96" comment="constant shaft rate (illustrative)"/>
    <coeff name="max_pitch_rate" unit="1/s" value="0.1"/>
  </propeller>
  <engine>
    <coeff name="telegraph_names" type="string" value="1 full, 2 half, 3 slow, 4 dead slow, 5 stop, 6 half astern"/>
    <table name="telegraph">
      <col name="position" unit="-"/><col name="pitch_ratio" unit="-"/>
      <row>1; 0.721</row>
      <row>2; 0.55</row>
      <row>3; 0.40</row>
      <row>4; 0.30</row>
      <row>5; 0.0</row>
      <row>6; -0.45</row>
    </table>
  </engine>''')
head = ('<?xml version="1.0"?>\n<!-- Written by tests/data/kvlcc2_cpp/generate.py from '
        'config/ships/kvlcc2/ship.xml (do not edit by hand). -->\n'
        '<ship name="KVLCC2 with a controllable-pitch propeller (test ship, deep water)">\n')
body = body.replace('<coeff name="provenance" type="string" value="',
                    '<coeff name="provenance" type="string" value="TEST SHIP: config/ships/kvlcc2 with '
                    'a controllable-pitch propeller (tests/data/kvlcc2_cpp/generate.py). ', 1)
open(os.path.join(here, 'ship.xml'), 'w').write(head + body)
