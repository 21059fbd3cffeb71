"""Reproducer of the helper nearfamily2's findings (issue 22 part 2, geometries next to d = 0, h = b).

Run from the worktree: PYTHONPATH=src:. python notes/nearfamily2-reproduce.py

1. The "wrong cells" of d = 1.9e-6, h = b at 2e-5 of nu0 (labels' cuts; notes/lead.md, helper
   nearfamily) are right: the sample of the 2-solution cells of label 1 (area 3.06e-8) lies within
   a pixel of the cut by C, and the layer raster's pixel there is of the label-0 region. A local
   raster about the sample (60 x 30 pixels, 1e-3 in s) shows the label-1 sliver at that row.
2. The joins: at eps = 1.2 v (v = 2 d / b, the variation of 4 (a2^2 + a3^2)), joined to |eps| the
   cells with the labels' cuts are 12 for 13; joined to |eps| - v / 2 (the level's least distance
   from 4 (a2^2 + a3^2), at the middle of the edge) 13, the family's.
"""

import numpy as np

from symmetric3rpr import Manipulator, _cell_curves
from symmetric3rpr import cells as module
from symmetric3rpr.cells import section_cells
from tests.test_cells import _layer_keys

m = Manipulator(1.0, 1.9e-6, 1.0)
edge = _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_WIDE)
k = edge * (1 + 2e-5)
cells = section_cells(m, k, by_labels=True)
sliver = [c for c in cells if c.count == 2 and c.labels == (1,)]
print(len(cells), "cells; the 2-solution cells of label 1:", [f"{c.area:.3e}" for c in sliver])
c = sliver[0]
s0, y0 = c.sample[2] / (c.sample[1] + c.sample[2]), c.sample[0]
print("value at its sample (16 count + label bits):", _layer_keys(m, np.array([c.sample]))[0])
s = s0 + 1e-3 * np.arange(-30, 31)
S, Y = np.meshgrid(s, y0 * np.exp(np.linspace(-0.3, 0.3, 7)))
keys = _layer_keys(m, np.stack([Y, (1 - S) * (k - Y), S * (k - Y)], -1).reshape(-1, 3)).reshape(S.shape)
for row in keys[::-1]:
    print("".join({33: "0", 34: "1"}.get(int(v), ".") for v in row))
print("(column 30 is the sample's; 0: 2 solutions of label 0, 1: of label 1, .: other)")

kept, distance = module.NEAR_FAMILY_RATIO, module._edge_distance
module.NEAR_FAMILY_RATIO = 0.0
for d in (5e-6, 2e-5):
    m = Manipulator(1.0, d, 1.0)
    edge = _cell_curves.edge_level(m, _cell_curves.NEAR_FAMILY_WIDE)
    rel = 1.2 * 2 * d
    module._edge_distance = lambda m, eps: eps
    old = len(section_cells(m, edge * (1 + rel), by_labels=True))
    module._edge_distance = distance
    new = len(section_cells(m, edge * (1 + rel), by_labels=True))
    print(f"d = {d:g} at 1.2 v: {old} cells joined to |eps|, {new} joined to |eps| - v/2 (the family: 13)")
module.NEAR_FAMILY_RATIO = kept
