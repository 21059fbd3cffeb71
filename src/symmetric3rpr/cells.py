r"""Where the assembly modes are: the cells of a slice and of a section, and their solutions.

The singular surfaces :math:`S_1` and :math:`S_2` (Section III) cut the slice
:math:`\rho_1^2 = c` of the joint space (the :math:`(\rho_2^2, \rho_3^2)` plane, Figures 5, 6)
and the section :math:`\nu = k` (the :math:`(\delta_2, \delta_3)` plane, Figure 8) into
connected regions, the *cells*. In a cell the direct kinematics has a constant number of
real solutions, and their assembly-mode labels (Section V) are constant.

The number of solutions. A joint point has one real :math:`(\psi, r)` per real root of the
cubic (9) (:math:`r` from (10) or (7)-(8)); each gives the two poses
:math:`g = \pm\sqrt{\rho_1^2/4 - r^2}` of (4) when :math:`\rho_1^2 > 4r^2`. So the count is 0,
2, 4 or 6. Crossing :math:`S_2` (:math:`g = 0`) one root gains or loses its pair of poses:
the count changes by 2. Crossing :math:`S_1` (:math:`C`, where two roots of (9) meet, with
real :math:`g` in the slice or section) two roots with their poses appear or disappear:
the count changes by 4.

The labels. The poses :math:`(\psi, r, g)` and :math:`(\psi, r, -g)` lie in opposite aspects
(:math:`\det J = 512\,bh\,g\,(r_\Gamma(\psi) - r)`) and have the same label: with the
representative :math:`g > 0`, the second is :math:`(\psi + \pi, -r, g)`, on the other side
of :math:`\Gamma`; its characteristic curve is :math:`c_\pm(\psi + \pi) = -c_\mp(\psi)` and
:math:`\Phi(\psi + \pi, -r) = \Phi(\psi, r)`, so it leaves :math:`C` at the same point of
the same arc (see :mod:`symmetric3rpr.assembly_modes`). Hence every real root of (9) with
real :math:`g` contributes one solution to each aspect, with the same label, and
``labels_minus`` always equals ``labels`` (the tests check it). Outside :math:`C` the
single root has label 0; inside :math:`C` the three roots have the labels 1, 2, 3, one
each. So across :math:`S_2` one label is added or removed.

Where the labels change. A pose has label 0 exactly when :math:`\Phi(\psi, r)`, the point
:math:`(\delta_2, \delta_3)` of its joint point, is outside :math:`C`. So the labels of the
roots change across the whole cylinder over :math:`C`, not only across its part :math:`S_1`:
on the rest of :math:`C` (where :math:`4r_\Gamma^2 > \rho_1^2`, the two roots meeting there
have no real :math:`g`) a root with real :math:`g` changes its label between 0 and an arc
label while the count stays. That part of :math:`C` is the image of a characteristic surface
(Section V), not a singularity, and it can run through a region bounded by :math:`S_1` and
:math:`S_2`: near the end of an arc of :math:`S_1`, :math:`C` continues tangent to :math:`S_2`
and cuts a thin horn off the neighbouring region, where the labels are not those of the rest
(e.g. :math:`b, d, h = 1.26605, 1.21494, -0.999515`, :math:`\rho_1^2 = 2.4688`: the labels
are ``(1,)`` on one side and ``(0,)`` on the other, with 2 solutions on both). The cells are
therefore cut by :math:`S_1`, :math:`S_2` and, by default, by the rest of :math:`C` (called
``"C"`` in :attr:`Cell.neighbours`), so that each cell has one set of labels; with
``by_labels=False`` they are exactly the regions cut by :math:`S_1` and :math:`S_2`, and the
labels are those at the sample.

The joint space has a boundary: no leg has a negative squared length, so a slice is the
quadrant :math:`\rho_2^2, \rho_3^2 \ge 0` and a section the triangle where every
:math:`\rho_i^2 \ge 0`. The cells are the connected regions of the joint space: the window
(the box around the curves, widened by a tenth) cut by the lines :math:`\rho_i^2 = 0`, then
by the curves; two regions that meet only through negative :math:`\rho_i^2` are two cells,
and where :math:`S_2` touches a line (on it :math:`\rho_i^2 = 4(r - a_i)^2`, a square) two
cells meet at a point. An arc on a line is ``"boundary"`` in :attr:`Cell.neighbours`, with
no cell beyond; the areas add up to the window's part of the joint space.

The cells are computed from the curves, not from a raster (:func:`slice_cells`,
:func:`section_cells`): every vertex is computed exactly (below), and the faces of the planar
graph the curves draw are traced by a half-edge traversal (:mod:`symmetric3rpr._arrangement`).
The polylines of the curves (turning at most 0.05 rad a segment, graded toward the vertices)
only draw them and place one curve inside a cell; the areas are integrals along the curves
themselves (Green's theorem, extrapolated on each segment to about :math:`10^{-13}` of a cell),
and each cell's sample is stepped off one of its edges by half the distance to every other
curve, so that a cell far thinner than a polyline's chord error keeps its area and a sample
inside it.

The vertices of a slice. The self-crossings of :math:`S_2` in closed form; the arc ends of
:math:`S_1` on :math:`S_2` (where :math:`4r_\Gamma^2 = c`, bisected to rounding); the cusps
(equation (14)); the crossings of :math:`S_2` with :math:`C`, found along :math:`C`: a point
of :math:`C` is on :math:`S_2` where the simple root :math:`(\psi_s, r_s)` of (9) there has
:math:`4r_s^2 = c`, the zeros of a closed-form function of the angle on :math:`C`, bracketed
on a sampling with every local extremum and bisected to rounding. (The discriminant of (9)
along :math:`S_2`, a trigonometric polynomial of degree 8 whose roots are these crossings,
loses its digits in small slices, where it is a quartic in a small :math:`\delta`.)

The vertices of a section, by bisection of closed-form functions: the arc ends of
:math:`S_1` (:math:`4r_\Gamma^2 = \rho_1^2`), placed on :math:`S_2` from their pose
:math:`(\psi, r_\Gamma, 0)`; the crossings of :math:`S_2` with :math:`C`, where the simple
root :math:`(\psi_s, r_s)` of (9) at the point of :math:`C` has :math:`4r_s^2 = \rho_1^2`; the
self-crossings of :math:`S_2`, where another root of (9) at a point of :math:`S_2` (the cubic
deflated by the known root) has :math:`4r^2 = \rho_1^2`. Only the bracketing is sampled (720
points per period and every local extremum, so that a close pair of zeros is not lost); a
zero without sign change (an extremum within :math:`10^{-12}` of 0) is a tangency of the two
curves, taken as one vertex of both and located to about the square root of the rounding.
Where half of :math:`S_2` runs along the edge :math:`\rho_1^2 = 0` (the example at
:math:`\nu = 4`, below) these functions would vanish along whole stretches: that half is taken
as the boundary it lies on, not as a curve.

Counts certain at the samples. Next to a cusp (9) has a near-triple root, which double
precision locates only to about the cube root of the rounding, so the count of
:func:`solution_count` at a point within about :math:`10^{-6}` of :math:`C` may be wrong.
Where the roots at a sample are that close, or a root has :math:`g^2` near 0, the count is
taken from the 60-digit roots of (9) (:func:`_certified_count`; only there, so ordinary cells
keep their speed), and where it differs from a count of double precision so are the labels
(those of the 60-digit poses, :func:`_certified_solutions`). That happens next to the lowest
:math:`\nu` (below). Cells below resolution, of area under ``RESOLUTION``
(:math:`10^{-18}`) of the total, are not resolved by the vertices in double precision: one
whose count or labels break the structure below is merged into the neighbour that restores
it (e.g. :math:`b, d, h = 3, 4, -3`, :math:`c = 0.004105045497645147`: a sliver of area
:math:`2\times10^{-23}` between :math:`S_2` and :math:`C`).

Degenerate levels. At a bifurcation value :math:`c = \beta_i` the cusp is on :math:`S_2` and
is the end of its arc; a maximum of :math:`4r_\Gamma^2` equal to :math:`c` is a touching
point, a vertex of both curves. Every result is checked before it is returned: the
structure of :func:`check_cell_structure` (with ``by_labels=False``, its part on the counts),
a positive area for every cell, no arc with one cell on both sides, the count at each sample
by two methods. A level that fails is refused with a ValueError saying that it is too close
to a bifurcation value (a section: to the lowest :math:`\nu`, or to a degenerate section)
and naming the nearest level that works; wrong cells are never returned.

Near and at a bifurcation value. Just past :math:`\beta_i` the cusp, the end of its arc (on
the branch of the cusp that leaves the slice) and a crossing of :math:`S_2` with the other
branch bound a small cell: in the normal form of the cusp it is :math:`O(\mu^2)` long and
:math:`O(\mu^3)` wide, :math:`\mu` proportional to :math:`c - \beta_i` (e.g. its vertices
:math:`10^{-11}` of the drawing apart at :math:`10^{-4}` relative, :math:`10^{-16}` at
:math:`10^{-8}`: double precision orders neither the curves there nor the vertices).
Where the arc end is within ``AT_CUSP`` (:math:`10^{-9}`) of the size of :math:`C` (of
:math:`S_1` and :math:`S_2` where smaller) from the cusp, the cell is below rounding (width under about :math:`10^{-13}`, area under
:math:`10^{-22}` of the drawing) and the cells are taken as at :math:`\beta_i` itself: the
arc end is put at the cusp, the crossing next to it dropped. At :math:`c = \beta_i` the cells
are those on either side of the cusp, which is one vertex: :math:`S_2` passes through it,
tangent to both branches of the cusp (and between them); the arc of :math:`S_1` ends there
on one branch, the other branch is the rest of :math:`C` (``"C"`` with ``by_labels``); the
small cell of the levels just above (and, cut by ``"C"``, just below) has shrunk to that
point. Near :math:`\beta_i` the cusp often lies close to a line
:math:`\rho_i^2 = 0`, or to the corner: crossings of :math:`C` with the line and touching
points of :math:`S_2` on it within :math:`10^{-8}` of the drawing are kept apart (they are
one vertex only at the same point of their curve); where the cells so built fail the checks
below, the meets within :math:`10^{-7}` of the drawing are joined by their points into one
vertex and the cells built again (e.g. an arc end next to a corner of a section). Measured
(``benchmarks/bench_cells.py``, ``refusals_near_bifurcations``, which re-measures it: random
geometries in the ranges of the tests' strategy, numpy seed 7, 16 positive bifurcation
values), levels refused at :math:`10^{-2}`, :math:`10^{-4}`, :math:`10^{-6}` and
:math:`10^{-8}` relative above a :math:`\beta_i` and at :math:`\beta_i`: 0, 0, 0, 0 and 0 of 16
(2026-12-21); their cells pass the raster checks of tests/test_cells.py (which checks some of
them, and the levels at both ends of ``LEVELS`` on thin, scaled and skewed geometries). Thin
triangles (:math:`|h|` from :math:`10^{-3}` to :math:`10^{-2}`, the same benchmark, the values in
the documented range): 0, 0, 0, 0 and 0 of 16 refused (2026-12-21, session 11; 0, 8, 3, 2, 2 in
session 10); with other seeds, both sides of :math:`\beta_i` and both settings of ``by_labels``
(``refusals_other_seeds``, seeds 1 to 4, 256 levels a seed), 0 refused, ordinary and thin
(2026-12-21, session 12; 1 of 256 with seeds 2 and 3 before: tiny :math:`1.01\beta_1` slices
with the labels' cuts, where the drawing is :math:`C`, about 500 times the slice's own curves
and :math:`10^8` times their structure at the corner, and ``AT_CUSP`` was of :math:`C`; it is
now of the slice's curves where they are smaller). In a thin triangle the cusp is sharp against the
size of :math:`C`: the small cell next to it can be below resolution with the arc end farther
than ``AT_CUSP`` from the cusp. Where the cells break the structure the slice is computed
again with the arc ends within ``SMALL_CELL_AT_CUSP`` (:math:`10^{-6}`) of a cusp put at it,
and kept only if an upper bound of the area of everything that changes is under
``RESOLUTION`` of the total (``_small_cells_at_cusps``); the rest are refused, never returned
wrong. Where two curves leave a vertex tangent to each other at an angle below the rounding
of the coordinates (an arc end of :math:`S_1` on :math:`S_2` in a thin triangle, at
:math:`2\times10^{-8}` rad), their order is decided in mpmath (40 digits) at equal distances
from the vertex (slices; ``symmetric3rpr._arrangement``).

Thin triangles' sections. A section of a thin triangle with poses is small against :math:`C`
(its triangle :math:`10^{-5}` to :math:`10^{-4}` across where :math:`C`, which does not depend
on the level, is about :math:`10^3`; :math:`|h|` from :math:`3\times10^{-3}` to
:math:`7\times10^{-3}`). The distances at the cusps are relative to the triangle
(``section_reach``, as ``_slice_reach`` for slices), the window is clipped again in its own box
(with the labels' cuts the box is that of the whole of :math:`C`, and corners clipped from it
lay off their lines by more than :math:`S_2` from the lines it touches), the joins are relative
to the window where the lines cut the box to under :math:`10^{-3}` of it, and the meets of
:math:`C` with the lines are sampled at its knots too. Until session 12, with the labels'
cuts, the cells on either side of a point where :math:`S_2` touches a line were joined: in a
scan of 4 thin geometries (bench_cells' random ones, seed 7, 10 levels each from the lowest
:math:`\nu`) 14 of the 40 levels came back wrong with the cuts, passing the structure's checks
(the bounded cells without the cuts, divided by those with them, off by 0.1 to 27 % of the
total; none now). tests/test_cells.py::test_sections_of_thin_triangles_touch_their_lines
checks such levels against rasters of counts and labels, and the cells with the cuts against
those without.
Just above the lowest :math:`\nu` (:math:`10^{-8}` above it) :math:`S_2` is an oval
:math:`10^{-3}` of the triangle across (its area :math:`10^{-8}` of the triangle's, growing
linearly with :math:`\nu` minus the lowest: the image of the small ellipsoid of poses about the
minimum), near the edge :math:`\rho_1^2 = 0`. Its poses have :math:`g^2` about
:math:`5\times10^{-8}` of :math:`\rho_1^2/4`, and two roots of (9) are :math:`4\times10^{-4}` rad
apart there: the direct kinematics in double precision finds no solution at the oval's sample,
the 60-digit roots two. Where a sample's count is in doubt and the 60-digit count differs from
one of double precision, the cell's count and labels are those of the 60-digit roots
(``_certified_solutions``: the poses rounded to doubles for their aspect and label); elsewhere
nothing changes. With the labels' cuts the drawing is the whole of :math:`C`, and a curve under
:math:`10^{-3}` of the drawing is refined to its own size (``symmetric3rpr._arrangement``; the
oval's polyline, refined to the size of :math:`C`, had its area off by half at
:math:`10^{-10}`; and in ordinary geometries, where :math:`S_2` is as small against :math:`C`
just above the lowest :math:`\nu`, by up to :math:`6\times10^{-6}` of itself against the cells
without the cuts at :math:`10^{-8}`, :math:`3\times10^{-7}` now: those ovals' areas are the
only change of ordinary cells). Last, a
thin triangle's section with the labels' cuts that fails is tried with the meets joined within
``THIN_JOIN`` (:math:`10^{-8}`) of the triangle and the touching points of :math:`S_2` on the
lines located as simple zeros (:func:`symmetric3rpr._cell_curves.s2_touches`): the joins of
:math:`10^{-7}` of it made one vertex of an arc end of :math:`S_1` and a crossing of :math:`C`
with a line :math:`5\times10^{-12}` apart (:math:`7\times10^{-8}` of the triangle), next to a
corner where :math:`S_2` touches both lines, and the cells leaked across the boundary. And the
tangencies of :math:`S_2` with :math:`C` (extrema of :math:`F = 4r_s^2 - \rho_1^2` along
:math:`C` within rounding of 0) are within :math:`10^{-12}` of the triangle's size
(``section_reach``) where that is under :math:`10^{-3}` of :math:`F`'s largest value, not of
the latter: :math:`F` reaches :math:`10^6` on :math:`C` far from a thin triangle, and an
extremum of :math:`-5\times10^{-7}` (0.6 of :math:`\rho_1^2` there) was taken for a tangency, a
vertex of both curves where they are :math:`1.5\times10^{-7}` apart (an arc with one cell on
both sides). The meets of a curve with the lines are sampled 64 times finer where the curve is
near the triangle (:math:`C` crossed a line twice, once off its segment, within one of 720
steps, and the crossing on it was missed: bench_cells' seed 3). tests/test_cells.py, ``test_thin_sections_just_above_the_lowest_nu``, checks the
ovals against the exact count (sympy) across them, the raster, the labels and the law of the
area at :math:`10^{-4}`; ``test_sections_of_thin_triangles_touch_their_lines`` the other three
levels.
Measured (``bench_cells.section_refusals``: 8 random geometries a seed and kind, the lowest
:math:`\nu` times :math:`1 + 10^{-2}, 1 + 10^{-4}, 1 + 10^{-6}, 1 + 10^{-8}` and 6 random
factors from 1 to 20, both settings of ``by_labels``): ordinary geometries 0 of 160 refused
(seeds 7 and 1); thin ones 0 of 124 and 0 of 120 (2026-12-22, session 13; 6 and 4 in session
12, 8 of the 10 :math:`10^{-8}` above the lowest :math:`\nu`; 15 and 22 before session 12; the
levels with poses below ``LEVELS[0]`` times ``length_scale(m)**2``, outside the documented
range, counted apart: 36 and 40); with ``seeds=(2, 3)``, 0 of 160 ordinary and 0 of 146 and 0 of
160 thin (1 of 160 with seed 3 before the finer sampling of the meets, above).

Next to the lowest :math:`\nu`. A little above the lowest :math:`\nu` :math:`k_0`
(:func:`symmetric3rpr.surfaces.lowest_nu`), :math:`S_2` is a loop about
:math:`\sqrt{k - k_0}` across, the poses over it within :math:`|g| \le \sqrt{(k - k_0)/12}` of
:math:`\Sigma_2` (a few times :func:`~symmetric3rpr.singularities.singular_tolerance` in thin
triangles 1e-8 above :math:`k_0`). Its turning points are the zeros of :math:`w` in closed
form (:func:`symmetric3rpr._cell_curves.section_s2`); until session 13 they were located to
:math:`10^{-12}` of the largest size of :math:`w`, so the loop had spurs of no width (five times
its length 1e-8 above :math:`k_0` in a thin triangle, 14 % in :math:`(1, -1, 0.0625)`), and the
double-precision counts at the samples were wrong (the two solutions :math:`\pm g` off by about
:math:`\sqrt{\varepsilon}` of the lengths, or rounded onto :math:`\Sigma_2`): such levels were
refused. tests/test_cells.py::test_sections_next_to_the_lowest_nu (and
``test_thin_sections_just_above_the_lowest_nu``, "Thin triangles' sections" above) checks them: the area with
solutions linear in :math:`k - k_0`, the labels those of :math:`10^{-4}` above, the samples' and
other points' counts exact (sympy), down to :math:`3\,\mathrm{tol}^2` above :math:`k_0` (where
:math:`|g|` is at most half the singular tolerance).

S2 along the boundary. For :math:`d = 0`, :math:`h = \pm b` (the paper's example) at
:math:`\nu = 4b^2`, :math:`r = 0` is a root of the quadratic of
:func:`symmetric3rpr.surfaces.s2_section_r` at every angle: half of :math:`S_2` draws the edge
:math:`\rho_1^2 = 0` of the triangle back and forth (poses with :math:`r = g = 0`). That half
is part of the boundary, not a curve of the joint space: :math:`S_2` is the rest, one loop
:math:`r = 2\bar r` that touches the edge at its middle :math:`(k/8, k/8)`, where :math:`C`
touches the edge from outside the triangle; :math:`S_1` ends at the corners :math:`(k/4, 0)`
and :math:`(0, k/4)`, through which :math:`C` passes, and those ends are vertices of the
boundary (the meets joined by their points, the corners among them). A piece of :math:`C`
where :math:`-g^2` only touches 0 from above (there, about :math:`10^{-6}` of its period) is
no arc of :math:`S_1`. The example's section :math:`\nu = 4` has 7 cells
(tests/test_cells.py checks them against the raster and the mirror symmetry).

Next to it, :math:`k = \nu_0(1 + \varepsilon)`, :math:`\nu_0 = 4b^2`
(:func:`symmetric3rpr._cell_curves.edge_level`). That half of :math:`S_2` (the small root
:math:`r_s` of the quadratic) runs back and forth along the edge: its first and last passes at
:math:`\rho_1^2 = 4r_s^2 \approx b^4\varepsilon^2/(9\bar r^2)` but for a hump of height
:math:`4b^2|\varepsilon|/3` and width about :math:`\sqrt{|\varepsilon|}` at the middle of the
edge, where it joins the loop; its middle pass, from one corner to the other, at about
:math:`b^2\varepsilon^2/2`; next to each corner it turns sharply, touching the line
:math:`\rho_i^2 = 0` there, and the arc of :math:`S_1` ends on it within about
:math:`|\varepsilon|^3/4` of the drawing from that point. Between that half and the edge lie two
cells that :math:`\nu_0` does not have (cut into six by the labels' cuts): one of 2 solutions
between the passes, mostly under the hump, of area about :math:`2.5`-:math:`2.8\,|\varepsilon|^{3/2}b^4`,
and one of none under the middle pass, about :math:`0.43\,\varepsilon^2 b^4`.

Near each corner the two passes run together (both at about :math:`b^2\varepsilon^2`) into a
hairpin whose tip touches the line at :math:`\rho_1^2 = y_T \approx b^2\varepsilon^2`: in
:math:`(\rho_i^2, \rho_1^2)` it is the parabola :math:`\rho_i^2 \approx (\rho_1^2 - y_T)^2/(b\varepsilon^2)^2`
(its width :math:`2b\varepsilon^2\sqrt{\rho_i^2}`), and the cell under the middle pass meets
the corner's cell of no solution only at the tip.
Four ranges:

* :math:`|\varepsilon| \ge` ``EDGE_WINDOW`` (:math:`10^{-3}`): resolved in double precision as
  any section.
* ``EDGE_RESOLVED`` (:math:`5\times10^{-8}`; :math:`5\times10^{-7}`, and :math:`2\times10^{-5}`, before) :math:`\le
  |\varepsilon| <` ``EDGE_WINDOW``: resolved in double precision (``_next_to_the_edge_level``)
  with three things done otherwise than at other levels (and a fourth below ``EDGE_CHART``). (1) The meets of the curves with the
  boundary are joined to the level's own scale: within :math:`|\varepsilon|^{3/2}/32` of the
  level (else :math:`\varepsilon^2`), not the ordinary :math:`10^{-7}` of the drawing, and kept
  within a hundredth of :math:`\varepsilon^2` of an end of their edge (not :math:`10^{-9}`, nor a
  hundredth of the join). That joins the arc end of :math:`S_1` and the tip next to it
  (:math:`b^2|\varepsilon|^3/4` apart: one vertex; the arc of :math:`S_2` between them is below
  rounding), keeps apart the crossings of :math:`C` with the edge and with the middle pass
  (:math:`b^2|\varepsilon|^{3/2}/2` apart, the piece of the cell under the middle pass between
  them, cut by the labels, lost when they were joined: 12 cells for 13 from
  :math:`9\times10^{-5}` down, and at :math:`10^{-4}` for :math:`b = 10^{-3}` while the window's
  margin had an absolute floor), and keeps the tip (:math:`b^2\varepsilon^2` from the corner,
  :math:`\varepsilon^2/4` of the edge: from :math:`5\times10^{-5}` down with the ordinary
  tolerances, and from :math:`1.6\times10^{-6}` down when kept only past a hundredth of the join,
  the cell under the middle pass came back joined to the corners' two cells of no solution, 7
  cells for 9, passing the structure's checks). (2) A touching point of :math:`S_2` on a line
  :math:`\rho_i^2 = 0` is located as the simple zero of :math:`r - a_i` along :math:`S_2`
  (:math:`\rho_i = 2(r - a_i)` on it; :func:`symmetric3rpr._cell_curves.s2_touches`), to
  rounding, not as a minimum of the distance to the line (a double zero, located to about
  :math:`10^{-8}` in angle: from :math:`10^{-5}` down the tip was then farther from the arc end
  than the join); a meet without such a zero next to it (the middle pass within
  :math:`10^{-12}` of the edge, from about :math:`10^{-6}` down) is no touching point. (3) The
  self-crossings of :math:`S_2` are the zeros of :math:`4r_\pm^2 - 4r^2` along it, :math:`4r^2`
  the :math:`\rho_1^2` of the pose itself, not :math:`(k - 4(\delta_2 + \delta_3))/3`, which
  loses its digits next to the edge (and found crossings of the two passes next to the
  corners, :math:`2b\varepsilon^2\sqrt{\rho_i^2}` apart, from about :math:`3\times10^{-6}` down).
  (4) Below ``EDGE_CHART`` (:math:`5\times10^{-7}`, the family only) the cells are built in the
  chart :math:`(X, Y) = (\rho_3^2, \rho_1^2)` (:func:`symmetric3rpr._cell_curves.edge_chart`,
  affine in :math:`\delta`, Jacobian 3/16), whose points are computed from their poses
  (:math:`Y = 4r^2` on :math:`S_2`, its small root as the product of the roots over the other),
  so that :math:`\rho_1^2` keeps its relative precision along the whole edge (in
  :math:`(\delta_2, \delta_3)` only :math:`10^{-16}b^2` of it: the cell under the middle pass,
  :math:`0.43\varepsilon^2b^4`, came out 0.36 to 0.45 of :math:`\varepsilon^2b^4` at
  :math:`10^{-7}`, 0.428 in the chart), and :math:`\rho_3^2` at the corner
  :math:`\rho_1^2 = \rho_3^2 = 0`; its domain is the triangle (the window holds it there), the
  joins' distance doubled (the chart stretches the section by 1.7 to 3.1); the areas, positions
  and boundaries are mapped back to :math:`\delta`, the samples are the chart's joint points.
  They are kept only with the shape of the level :math:`\nu_0(1 \pm` ``EDGE_WINDOW``) on the same
  side (each cell's count, labels, how many neighbour cells it has and whether it is on the
  boundary: every resolved level has it), else refused: the chart's wrong cells closer to
  :math:`\nu_0` (below) have another.
  Also for the geometries whose :math:`4(a_2^2 + a_3^2)` varies by at most ``NEAR_FAMILY_WIDE``
  (:math:`6.7\times10^{-4}`) of its mean (e.g. :math:`d = 10^{-6}` or :math:`2\times10^{-5}`,
  :math:`h = b`), from ``NEAR_FAMILY_RATIO`` (1.5) times that variation :math:`v` on (at least
  ``EDGE_CHART``), with the joins of (1) scaled to :math:`|\varepsilon| - v/2`, the least distance
  of the level from :math:`4(a_2^2 + a_3^2)` (at the middle of the edge), not to
  :math:`|\varepsilon|`: joined to :math:`|\varepsilon|` some levels came back wrong with the labels'
  cuts from about :math:`1.3v` down; closer than :math:`v/2` the near-edge half of :math:`S_2`
  touches the edge (:math:`4(a_2^2 + a_3^2) - k` changes sign along it), a structure the family
  does not have (``NEAR_FAMILY_RATIO``'s figures); those whose variation is at most
  ``NEAR_FAMILY_CLOSE`` (:math:`2.5\times10^{-8}`, e.g. :math:`d = 10^{-12}, 10^{-9}, 10^{-8}`)
  from ``EDGE_CHART`` on, as the family (their own structure next to the corners, of the size
  of the variation, under :math:`\varepsilon/20`; ``NEAR_FAMILY_CLOSE`` has what failed farther
  from the family). tests/test_cells.py,
  ``test_the_sections_next_to_nu_4_resolved``, checks them from :math:`10^{-7}` (and
  ``test_the_sections_next_to_nu_4_resolved_or_refused`` from :math:`5\times10^{-8}`) to
  :math:`10^{-3}` (on the example, scaled by :math:`10^{-3}`, 0.3, 2, :math:`10^{3}` and
  mirrored, :math:`h = -b`): the harness's raster, the cells at :math:`10^{-3}`, the mirror, the
  laws of the two areas above, and a raster of the layer along the edge in :math:`\rho_1^2`
  itself (from :math:`10^{-2}\varepsilon^2` to :math:`3|\varepsilon|`, geometric), where every
  region that stays in the layer holds the sample of one cell, of its count (with the labels'
  cuts, and of the labels of the direct kinematics) and area; the wrong cells of before fail it
  (``test_the_layer_check_finds_the_wrong_cells_of_before``,
  ``test_the_layer_check_finds_wrong_joins_next_to_nu_4``).
  ``test_the_sections_next_to_nu_4_of_geometries_next_to_the_example_resolved`` checks
  :math:`d = 10^{-12}, 10^{-6}` at :math:`\pm3\times10^{-5}`, :math:`\pm5\times10^{-5}`, and
  ``test_the_sections_next_to_nu_4_close_to_the_family_resolved`` those within
  ``NEAR_FAMILY_CLOSE`` from :math:`10^{-5}` down to :math:`5\times10^{-7}`.
* :math:`|\varepsilon| \le` ``NEAR_EDGE`` (:math:`4\times10^{-13}`, the family only): the level is
  taken as :math:`\nu_0` for :math:`S_2`: that half is the edge and the loop is that of
  :math:`\nu_0`, :math:`r = 2\bar r` (within :math:`5|\varepsilon|b^2` of the level's);
  :math:`S_1`, :math:`C` and the triangle are the level's. The cells between that half and the
  edge (and the pieces the labels' cuts make of them, and those at the corners within about
  :math:`\varepsilon^2`) are dropped: by their law under :math:`3|\varepsilon|^{3/2}b^4`,
  below ``RESOLUTION`` of the triangle's :math:`1.5\,b^4`. The cells are those of
  :math:`\nu_0`, with their counts, labels and areas to the change of the triangle
  (``test_the_sections_next_to_nu_4_taken_as_nu_4``, every check of the harness at the level).
* Between the two: refused, the message naming a level that works
  (:math:`\nu_0(1 \pm` ``NEAR_EDGE``/2) or :math:`\nu_0(1 \pm 2` ``EDGE_RESOLVED``)). Double
  precision does not resolve the chart there: it keeps :math:`\rho_1^2` along the edge and
  :math:`\rho_3^2` at one corner, but at the other, :math:`\rho_1^2 = \rho_2^2 = 0`, its
  :math:`X = \rho_3^2 \approx k` keeps :math:`\rho_2^2` only to about :math:`10^{-15}b^2`,
  and the structure next to the tip of :math:`S_2` there (the tip, the arc end of :math:`S_1`,
  the crossings of :math:`C` with the lines and the passes, about :math:`\varepsilon^2b^2`
  across) is under it from about :math:`3\times10^{-8}` down: some levels are refused from
  :math:`7\times10^{-8}` down (most at :math:`3\times10^{-8}`), and at :math:`\pm2\times10^{-8}` and
  :math:`\pm10^{-8}` the chart returns wrong cells passing the structure's and the harness's
  checks (6 to 8 cells for 9, the cell under the middle pass lost, without the labels' cuts:
  ``EDGE_RESOLVED``'s figures), which the check of the shape refuses. In
  :math:`(\delta_2, \delta_3)` (before the chart) the limit was :math:`5\times10^{-7}`: the two
  passes of :math:`S_2` next to each corner, :math:`2b\varepsilon^2\sqrt{\rho_i^2}` apart,
  under the rounding of coordinates of size :math:`b^2` from about :math:`10^{-7}` up, and the
  area under the middle pass from coordinates of size :math:`b^2` (0.358 to 0.446
  :math:`\varepsilon^2b^4` at :math:`10^{-7}`: ``EDGE_RESOLVED``'s figures); 8 cells for 9 at
  :math:`1.7\times10^{-8}` (session 11). The chart's vertices next to the corner
  :math:`\rho_1^2 = \rho_3^2 = 0` and the middle of the edge are located to their relative
  precision (the arc end of :math:`S_1` with :math:`\rho_1^2` on :math:`C` in the chart's closed
  form, :math:`r_\Gamma` without :math:`1 - \cos^2\psi`, and bisected to adjacent floats; the
  crossings of :math:`C` with the middle pass with the same :math:`\rho_1^2`: within
  :math:`10^{-5}` and :math:`10^{-3}\varepsilon^2b^2` of mpmath's, where they were off by up to
  :math:`6.4\varepsilon^2b^2` at :math:`10^{-8}`), but not next to the other corner, whose arc end's
  angle :math:`\psi \approx \pi/2` is rounded to about :math:`10^{-16}`: its :math:`\rho_1^2`
  is up to :math:`5\times10^{-16}b^2` off at every level (``EDGE_RESOLVED``'s figures).
  The half :math:`\rho_3^2 \le \rho_2^2` of the triangle in that chart, glued to its mirror
  image (tried on 2026-12-22, not kept), holds only the corner where the chart is precise, but
  it does not resolve the levels below :math:`5\times10^{-8}` either: at the middle of the edge,
  where the mirror meets it, :math:`X` is about :math:`k/2`, whose rounding (about
  :math:`10^{-16}k`) is that of the piece of the mirror under the middle pass
  (:math:`\varepsilon^2k/8`) from about :math:`3\times10^{-8}` down, and the order of the curves
  where they meet the mirror is lost: most levels at :math:`3\times10^{-8}` and :math:`10^{-8}`
  failed its checks (a face on both sides of the boundary), and some came back wrong, passing
  the structure's checks (7 cells for 9 at :math:`\pm10^{-8}`, :math:`b = 10^3`, without the
  labels' cuts). A chart centred on the mirror would be needed there as well.
  The cells between that half and the edge are too large to drop (at :math:`10^{-12}`, about
  :math:`2.5\times10^{-18}b^4`, above ``RESOLUTION``). The sections of a geometry whose
  :math:`4(a_2^2 + a_3^2)` varies by at most ``NEAR_FAMILY_WIDE`` of its mean :math:`\nu_0` are
  refused within ``NEAR_FAMILY_RATIO`` (1.5) times that variation of :math:`\nu_0` (at least
  ``EDGE_CHART``; but for those within ``NEAR_FAMILY_CLOSE`` of it: below ``EDGE_CHART``, the chart using
  :math:`4(a_2^2 + a_3^2) = 4b^2`); :math:`\nu_0` itself of a geometry next to the family (not
  in it) is refused too. Resolving the rest would take coordinates that keep their relative
  precision at both corners at once (:math:`\rho_1^2` with :math:`\rho_3^2` at one corner, with
  :math:`\rho_2^2` at the other: no one chart of floats does; two glued along the middle of the
  edge, or the half of the triangle on one side of the mirror :math:`\delta_2 = \delta_3` in the
  chart :math:`(\rho_3^2, \rho_1^2)` glued to its mirror image, would) and, for the tip and the
  arc end (their angles :math:`\varepsilon^3` apart at angles of about :math:`\varepsilon`),
  extended precision.

A loop below rounding at a corner. Just below the example's :math:`\beta_3 = 2` the cusp lies
within :math:`2 - c` of the corner :math:`\rho_2^2 = \rho_3^2 = 0`, inside a loop of :math:`S_2`
of that size (at :math:`c = 2` the loop has shrunk to the cusp, where :math:`S_2` touches both
lines). A loop of :math:`S_2` that stays within ``TINY_LOOP`` (:math:`10^{-12}`) of the
drawing's size of its self-crossing holds only cells below ``RESOLUTION`` (of area under
:math:`10^{-24}` of the drawing) whose vertices double precision cannot order: the
self-crossing is dropped, and the cells are those of the level where the loop is a point. So
:math:`\beta_3` as computed, :math:`2 - 4\times10^{-16}`, and the levels down to
:math:`2 - 10^{-12}` have the cells of :math:`c = 2` (its corner cell of no solution, area
3.07, apart from the neighbour of two solutions across :math:`S_2`). A face of negative area
(a trace that the vertices do not resolve) is never merged as a cell below resolution: the
level is refused instead (1e-13 below 2 so lost its six-solution cell).

Both arc ends at the cusp. Below the example's :math:`\beta_3` the cusp at :math:`\pi/4` is
an extremum of :math:`r_\Gamma`: the arcs of :math:`S_1` on both of its branches end on
:math:`S_2` near it, and the corner holds, besides the loop of :math:`S_2`, cells of 2, 4 and 4
solutions about :math:`\mu = 2 - c` long and :math:`\mu^{3/2}` wide (their area
:math:`10^{-20}` of the drawing at :math:`\mu = 10^{-8}`). Where both ends are within
``AT_CUSP`` of the cusp (from about :math:`\mu = 5\times10^{-9}` down), these cells are below
resolution and double precision cannot order their vertices; the level is taken as
:math:`\beta_3`: the gap of :math:`C` between the two ends is closed, the cusp is one point
where :math:`S_1` touches :math:`S_2`, and the loop of :math:`S_2` and its crossings with
:math:`C` within four times ``AT_CUSP`` of the cusp, which shrink to it at :math:`c = 2`, are
dropped. The cells are then those of :math:`c = 2`, each with its count and its area to
:math:`10^{-8}`, without the small ones (tests/test_cells.py,
``test_slices_next_to_beta_3_with_the_cusp_at_the_corner``, checks levels from
:math:`2 - 7\times10^{-9}` to :math:`2 - 2\times10^{-12}` and just above 2, and the scaled and
mirrored family :math:`d = 0`, :math:`h = \pm b`, against the raster and against
:math:`\beta_3`).

Not handled: the sections of :math:`d = 0`, :math:`h = \pm b` between ``NEAR_EDGE``
(:math:`4\times10^{-13}`) and ``EDGE_RESOLVED`` (:math:`5\times10^{-8}`, relative) of
:math:`\nu = 4b^2`, and of the geometries next to that family within ``NEAR_FAMILY_RATIO`` (1.5) times the variation of
their :math:`4(a_2^2 + a_3^2)` (at least ``EDGE_CHART``)
of their :math:`\nu_0` (above); they are refused
(the message names a level that works). Sections just above the lowest :math:`\nu` or at a tangency of their curves
may be refused as above (thin triangles' sections: none of 244 in the benchmark, above), and so may
slices of thin triangles near a bifurcation value (above).
"""

from __future__ import annotations

from dataclasses import dataclass, replace

import mpmath
import numpy as np

from ._arrangement import arrangement, face_point, hull_area_bound, segment_table
from ._cell_curves import (
    EDGE_CHART,
    EDGE_RESOLVED,
    EDGE_WINDOW,
    NEAR_EDGE,
    NEAR_FAMILY_CLOSE,
    NEAR_FAMILY_RATIO,
    NEAR_FAMILY_WIDE,
    SMALL_CELL_AT_CUSP,
    chart_domain,
    edge_chart,
    edge_level,
    moved_end_regions,
    near_edge_level,
    s2_touches,
    section_curves,
    section_reach,
    slice_curves,
    with_domain,
)
from ._validation import finite_scalar, flag, last_axis, level, takes_manipulator
from .assembly_modes import assembly_mode_label, length_scale
from .coordinates import joint_from_nu_delta
from .singularities import aspect, critical_r
from .surfaces import lowest_nu

__all__ = [
    "Cell",
    "solution_count",
    "slice_cells",
    "section_cells",
    "check_cell_structure",
    "LEVELS",
    "LEVEL_FLOOR",
]

_BLOCK = 8192  # joint points counted together (temporaries stay in cache)

LEVELS = (1e-10, 1e10)
"""The levels :func:`slice_cells` accepts, relative to ``length_scale(m)**2``
(:func:`symmetric3rpr.assembly_modes.length_scale`), and at least ``LEVEL_FLOOR``;
:func:`section_cells` accepts any positive level up to the same upper bound, but for the levels
with poses (above :func:`symmetric3rpr.surfaces.lowest_nu`) below the same lower bound, which
only thin triangles have (their triangle is then under about 1e-8 of the size of :math:`C`:
``_below_resolution``). Beyond, the arcs
of the curves are below the rounding of the drawing's size (tests/test_validation.py checks
both ends on thin, skewed and scaled geometries; at 1e-12 of it no slice of five geometries
is resolved)."""

LEVEL_FLOOR = 0.0
r"""The least level :math:`\rho_1^2` of :func:`slice_cells`, absolute: none (0) since every tolerance
of the cells scales with the manipulator. It was 1e-9 while three did not (the window's margin,
in :mod:`symmetric3rpr._cell_curves` and :mod:`symmetric3rpr._arrangement`, at least 1e-4; the
pairing of the self-crossings of :math:`S_2` within 1e-7 of one plus the drawing's size): below a
size of about 1e-3 they were relatively coarse, and the cells of a manipulator of size 1e-5 came
back with regions joined (4 cells of a section for 6). Scaling a manipulator and a level by a
power of two now scales every float of the cells exactly (tests/test_cells.py,
``test_cells_scale_with_the_manipulator``)."""


# ------------------------------------------------------------------ the count
def _joint_points(rho_sq):
    """``rho_sq`` as a finite, nonnegative float array (..., 3): TypeError or ValueError (``_validation``)."""
    rho_sq = last_axis("rho_sq", rho_sq, 3)
    if np.any(rho_sq < 0):
        raise ValueError("rho_sq must be nonnegative (squared leg lengths)")
    return rho_sq


@takes_manipulator
def solution_count(m, rho_sq):
    r"""The number of distinct real solutions of the direct kinematics at joint points.

    The real roots :math:`(\psi, r)` of the cubic (9), with :math:`r` from (10) (the
    closed-form solver of :meth:`Manipulator.direct_kinematics`, which writes (9) in a
    rotated angle so that :math:`\psi = \pm\pi/2` is an ordinary root), each counted twice
    where :math:`\rho_1^2 > 4r^2` (the two opposite :math:`g` of (4)). Nothing else of the
    direct kinematics is computed (no :math:`g`, no ordering, no output poses), which
    makes it faster on the same points.

    Parameters
    ----------
    m : Manipulator
    rho_sq : array_like, shape (3,) or (..., 3)
        Squared leg lengths :math:`(\rho_1^2, \rho_2^2, \rho_3^2)`, finite and nonnegative.

    Returns
    -------
    int or ndarray of int, shape (...)
        0, 2, 4 or 6, the count of :meth:`~symmetric3rpr.kinematics.Manipulator.direct_kinematics`
        (whose Notes say how close to :math:`C` it is exact: farther than
        :data:`~symmetric3rpr.kinematics.EXACT_DISTANCE` :math:`\varepsilon\,(w_C + \max_i \rho_i^2)`).
        Closer to :math:`C` (on :math:`S_1`) a double root of (9) counts as two roots, and a
        point outside :math:`C` may be counted as its neighbours inside are (four
        solutions more, never fewer). On :math:`S_2` a double solution (:math:`g = 0`) is
        not counted.

    Examples
    --------
    >>> import numpy as np
    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.cells import solution_count
    >>> m = Manipulator(1, 0, 1)
    >>> solution_count(m, m.leg_lengths_squared(np.pi / 4, 1.1, 0.4))  # the goal of Section V
    2
    >>> solution_count(m, [[4.0, 3.0, 3.0], [4.0, 30.0, 30.0]])
    array([6, 0])
    """
    rho_sq = _joint_points(rho_sq)
    flat = rho_sq.reshape(-1, 3)
    out = np.empty(flat.shape[0], dtype=int)
    for start in range(0, flat.shape[0], _BLOCK):
        block = flat[start : start + _BLOCK].T
        delta2 = (block[1] - block[0]) / 4.0
        delta3 = (block[2] - block[0]) / 4.0
        # delta known to the rounding of the leg lengths, as in Manipulator.direct_kinematics
        delta_err = np.finfo(float).eps * np.maximum(np.maximum(block[0], block[1]), block[2])
        _, r = m.psi_r_solutions(delta2, delta3, delta_err)
        # NaN r (no k-th real root) compares False.
        out[start : start + _BLOCK] = 2 * np.count_nonzero(r * r < block[0] / 4.0, axis=0)
    out = out.reshape(rho_sq.shape[:-1])
    return int(out) if out.ndim == 0 else out


def _labels_by_aspect(m, poses, side):
    r"""The sorted labels (:func:`~symmetric3rpr.assembly_modes.assembly_mode_label`) of the poses (n, 3) in aspects +1 and -1.

    ``side``: each pose's aspect, 0 for a pose singular in floating point (no label).
    """
    regular = side != 0
    labels = (
        np.atleast_1d(assembly_mode_label(m, *poses[regular].T)) if regular.any() else np.zeros(0, dtype=int)
    )
    plus = tuple(sorted(int(v) for v in labels[side[regular] > 0]))
    minus = tuple(sorted(int(v) for v in labels[side[regular] < 0]))
    return plus, minus


def _solutions_and_labels(m, joint):
    r"""Number of distinct real solutions at one joint point, sorted labels in aspects +1 and -1.

    The joint point is a cell's sample, strictly inside the cell, so none of its solutions is
    singular, however close to :math:`S_1 \cup S_2` a thin cell puts it: each solution of
    :meth:`~symmetric3rpr.kinematics.Manipulator.direct_kinematics` is counted once (a pose
    appears twice only on :math:`S_1 \cup S_2`), its aspect is the sign of :math:`\det J`
    (:func:`symmetric3rpr.singularities.aspect`) and its label that of
    :func:`symmetric3rpr.assembly_modes.assembly_mode_label`, with no tolerance. A solution
    exactly singular in floating point (``aspect`` refuses it) belongs to no aspect; the
    caller's checks then refuse the cell.
    """
    poses = m.direct_kinematics(joint)
    poses = np.unique(poses[np.isfinite(poses[:, 0])], axis=0)
    if len(poses) == 0:
        return 0, (), ()
    try:
        side = np.atleast_1d(aspect(m, *poses.T))
    except ValueError:  # a solution with det J = 0 in floating point: of no aspect
        side = np.array([_aspect_or_zero(m, pose) for pose in poses])
    return (len(poses), *_labels_by_aspect(m, poses, side))


def _solutions_and_labels_of(m, joints):
    """:func:`_solutions_and_labels` at joint points (n, 3): one call of the direct kinematics,
    of ``aspect`` and of the labels for all of them (each is elementwise), the points one by
    one where a solution is singular in floating point. A list of n triples."""
    poses = [np.unique(p[np.isfinite(p[:, 0])], axis=0) for p in m.direct_kinematics(joints)]
    flat = np.concatenate([np.empty((0, 3)), *poses])
    if len(flat) == 0:
        return [(0, (), ()) for _ in poses]
    try:
        side = np.atleast_1d(aspect(m, *flat.T))
        labels = np.atleast_1d(assembly_mode_label(m, *flat.T))
    except ValueError:  # a solution with det J = 0 in floating point: each point on its own
        return [_solutions_and_labels(m, joint) for joint in joints]
    out, start = [], 0
    for p in poses:
        mine, lab = side[start : start + len(p)], labels[start : start + len(p)]
        start += len(p)
        out.append(
            (
                len(p),
                tuple(sorted(int(v) for v in lab[mine > 0])),
                tuple(sorted(int(v) for v in lab[mine < 0])),
            )
        )
    return out


def _aspect_or_zero(m, pose):
    """The aspect of one pose, 0 where det J = 0 in floating point."""
    try:
        return int(aspect(m, *pose))
    except ValueError:
        return 0


_DOUBT_GAP = 1e-3  # roots of (9) closer than this (chordal, in tan psi) are checked in 60 digits
_DOUBT_G2 = 1e-6  # a root with g^2 within this (relative) of 0 is checked in 60 digits
_DIGITS = 60


def _count_in_doubt(m, joint):
    r"""Whether the count of double precision at one joint point may be wrong.

    Near a double or triple root of (9) (near :math:`C` or a cusp) the roots of double
    precision are off by up to the square or cube root of the rounding (:math:`10^{-8}`,
    :math:`10^{-5}`), and near :math:`S_2` the sign of :math:`g^2` is in doubt: where two of
    the three roots (complex ones included) are within ``_DOUBT_GAP`` of each other (the
    chordal distance of :math:`\tan\psi`, which treats :math:`\psi = \pm\pi/2` as any other),
    or a real root has :math:`|g^2|` within ``_DOUBT_G2`` of :math:`\rho_1^2/4 + r^2`.
    """
    coeffs = m.cubic_coefficients((joint[1] - joint[0]) / 4.0, (joint[2] - joint[0]) / 4.0)
    roots = np.roots(coeffs) if np.any(coeffs) else np.zeros(0)
    if len(roots) < 3:  # a root at infinity (psi = pi/2) or a degenerate cubic: no shortcut
        return True
    norm = np.sqrt(1.0 + np.abs(roots) ** 2)
    gap = np.abs(roots[:, None] - roots[None, :]) / (norm[:, None] * norm[None, :])
    if np.min(gap[np.triu_indices(3, 1)]) < _DOUBT_GAP:
        return True
    real = roots[np.abs(roots.imag) <= 1e-9 * norm].real
    psi = np.arctan(real)
    a2, a3 = m.b * np.cos(psi), m.d * np.cos(psi) + m.h * np.sin(psi)
    d2, d3 = (joint[1] - joint[0]) / 4.0, (joint[2] - joint[0]) / 4.0
    r = (a2 * (a2 * a2 - d2) + a3 * (a3 * a3 - d3)) / (2.0 * (a2 * a2 + a3 * a3))
    g2 = joint[0] / 4.0 - r * r
    return bool(np.any(np.abs(g2) < _DOUBT_G2 * (joint[0] / 4.0 + r * r)))


def _certified_roots(m, joint):
    r"""The real roots :math:`(\psi, r, g^2)` of (9) at one joint point, in 60 digits (mpmath numbers).

    The joint point's doubles are exact rationals; the coefficients of (9) in
    :math:`t = \tan\psi` (:meth:`~symmetric3rpr.kinematics.Manipulator.cubic_coefficients`)
    are computed from them in 60 digits (exactly), their roots by :func:`mpmath.polyroots`
    (a root at :math:`\psi = \pi/2` where the leading one vanishes), :math:`r` from (7)-(8)
    in least squares and :math:`g^2 = \rho_1^2/4 - r^2` of (4).
    """
    with mpmath.workdps(_DIGITS):
        b, d, h = (mpmath.mpf(float(x)) for x in (m.b, m.d, m.h))
        r1, r2, r3 = (mpmath.mpf(float(x)) for x in joint)
        d2, d3 = (r2 - r1) / 4, (r3 - r1) / 4
        common = d2 * d - b * d3
        coeffs = [
            d2 * h,
            common + b * h * h,
            d2 * h + (2 * b * d * h - b * b * h),
            common + (b * d * d - b * b * d),
        ]
        psis = [mpmath.pi / 2] if coeffs[0] == 0 else []
        while coeffs and coeffs[0] == 0:
            coeffs = coeffs[1:]
        roots = mpmath.polyroots(coeffs, maxsteps=400, extraprec=4 * _DIGITS) if len(coeffs) > 1 else []
        small = mpmath.mpf(10) ** (-_DIGITS // 2)
        psis += [mpmath.atan(mpmath.re(t)) for t in roots if abs(mpmath.im(t)) <= small * (1 + abs(t))]
        out = []
        for psi in psis:
            a2, a3 = b * mpmath.cos(psi), d * mpmath.cos(psi) + h * mpmath.sin(psi)
            r = (a2 * (a2 * a2 - d2) + a3 * (a3 * a3 - d3)) / (2 * (a2 * a2 + a3 * a3))
            out.append((psi, r, r1 / 4 - r * r))
    return out


def _certified_count(m, joint):
    r"""The number of real solutions at one joint point from the 60-digit roots of (9).

    Each real root of :func:`_certified_roots` counted twice where :math:`g^2 > 0`. Right unless
    the point is within about :math:`10^{-25}` of :math:`S_1 \cup S_2`.
    """
    return 2 * sum(1 for _, _, g2 in _certified_roots(m, joint) if g2 > 0)


def _certified_solutions(m, joint):
    r"""The count and sorted labels in aspects +1 and -1 at one joint point, from its 60-digit roots.

    As :func:`_solutions_and_labels`, but the poses are those of :func:`_certified_roots` (each
    root with :math:`g^2 > 0` gives :math:`(\psi, r, \pm g)`), rounded to doubles for their aspect
    and label: where double precision misses or adds a pair of poses (a sample whose
    :math:`g^2` is :math:`10^{-8}` of :math:`\rho_1^2/4`, inside the small :math:`S_2` of a thin
    triangle's section just above the lowest :math:`\nu`, where two roots of (9) are close).
    A pose of no aspect in doubles gives no label (the caller's checks refuse the cell).
    """
    poses = []
    for psi, r, g2 in _certified_roots(m, joint):
        if g2 > 0:
            g = float(mpmath.sqrt(g2))
            poses += [(float(psi), float(r), g), (float(psi), float(r), -g)]
    if not poses:
        return 0, (), ()
    poses = np.array(poses)
    side = np.array([_aspect_or_zero(m, pose) for pose in poses])
    return (len(poses), *_labels_by_aspect(m, poses, side))


# ------------------------------------------------------------------ records
@dataclass(frozen=True, eq=False)
class Cell:
    r"""A cell of a slice or section: a connected region of the joint space cut by :math:`S_1` and :math:`S_2`.

    Attributes
    ----------
    count : int
        Number of real solutions of the direct kinematics in the cell (0, 2, 4 or 6).
    labels : tuple of int
        Sorted assembly-mode labels (Section V) of the solutions in aspect +1.
    labels_minus : tuple of int
        The same for aspect -1. Always equal to ``labels``: :math:`g \mapsto -g` maps the
        solutions of one aspect onto those of the other and keeps the label (module
        docstring).
    sample : ndarray, shape (3,)
        A joint point :math:`(\rho_1^2, \rho_2^2, \rho_3^2)` strictly inside the cell, every
        :math:`\rho_i^2 \ge 0`.
    position : ndarray, shape (2,)
        The same point in the plane of the slice :math:`(\rho_2^2, \rho_3^2)` or of the
        section :math:`(\delta_2, \delta_3)`.
    area : float
        Area in that plane; for a cell that reaches the window's edge, of its part inside the
        window. The areas of all cells add up to the area of the window's part of the joint
        space (the window cut by the lines :math:`\rho_i^2 = 0`).
    bounded : bool
        False for a cell that reaches the window's edge: in a slice the one outer cell (the
        quadrant is unbounded); in a section those that reach it where the window cuts the
        triangle (none when the triangle lies inside the window).
    neighbours : tuple of (int, str)
        ``(index, surface)`` for each cell sharing a boundary arc with this one, ``surface``
        ``"S1"`` or ``"S2"`` the curve of that arc, or ``"C"`` for the rest of the curve
        :math:`C` (no singularity; only the labels change across it); last
        ``(None, "boundary")`` if the cell reaches the boundary of the joint space (a line
        :math:`\rho_i^2 = 0`, beyond which there is no cell).
    boundary : tuple of ndarray (k, 2)
        Closed polygons (first point not repeated): the outer boundary, counterclockwise,
        then the boundaries of the holes, clockwise. Its pieces on the boundary of the joint
        space and on the window's edge are straight.
    """

    count: int
    labels: tuple
    labels_minus: tuple
    sample: np.ndarray
    position: np.ndarray
    area: float
    bounded: bool
    neighbours: tuple
    boundary: tuple


# ------------------------------------------------------------------ the cells


_DOMAIN = ("boundary", "window")  # the surfaces of the edges of the window's part of the joint space


def _cells(m, branches, to_joint, exact, polygon):
    """The cells of the arrangement of ``branches`` inside ``polygon``, as :class:`Cell` records.

    ``branches`` end with the edges of ``polygon`` (:func:`with_domain`), counterclockwise,
    so that the face on the left of each is inside. Faces outside (beyond the boundary, or
    bounded by pieces of the rest of :math:`C` outside the joint space, whose sample is
    outside) are no cells. The cells reaching the window first, then by decreasing area.
    """
    edges, faces, face_of, _ = arrangement(branches, polygon, exact)

    def valid(points):
        return np.all(to_joint(points) >= 0.0, axis=-1)

    segments = segment_table(edges)
    domain = [e for e, edge in enumerate(edges) if edge[3] in _DOMAIN]
    outside = {len(faces) - 1} | {face_of[2 * e + 1] for e in domain}
    inside = {face_of[2 * e] for e in domain}  # on the left of an edge of the polygon
    if outside & inside:
        raise _Unresolved("a face is on both sides of the boundary")
    points = {}
    for f, face in enumerate(faces):
        if f in outside:
            continue
        point = face_point(face["halfedges"], edges, segments, valid)
        if point is None:  # a face thinner than rounding
            raise _Unresolved("a cell is thinner than rounding")
        if not valid(point[None])[0]:
            if f in inside:  # a cell of the joint space with its sample outside: not resolved
                raise _Unresolved("a cell's sample is outside the joint space")
            outside.add(f)  # bounded by the rest of C outside the joint space
            continue
        points[f] = point
    # every arc of S1, S2 or C in the joint space separates two cells (the count or the labels
    # change across it); one with a cell on both sides is a vertex whose order of exits is not
    # resolved
    if any(face_of[2 * e] == face_of[2 * e + 1] and face_of[2 * e] not in outside for e in range(len(edges))):
        raise _Unresolved("an arc has the same cell on both sides")
    # the cells tile the polygon: a face on the wrong side (a curve within rounding of the
    # boundary, e.g. S1 within rho1^2 of a line in a small slice) breaks the sum
    x, y = polygon[:, 0] - polygon[0, 0], polygon[:, 1] - polygon[0, 1]
    whole = 0.5 * float(np.sum(x * np.roll(y, -1) - np.roll(x, -1) * y))
    if abs(sum(faces[f]["area"] for f in points) - whole) > 1e-9 * whole:
        raise _Unresolved("the cells do not tile the window's part of the joint space")
    reach = {f: any(edges[h // 2][3] == "window" for h in faces[f]["halfedges"]) for f in points}
    order = sorted(points, key=lambda f: (not reach[f], -faces[f]["area"]))
    new = {f: i for i, f in enumerate(order)}
    if not order:
        return []
    joints = to_joint(np.array([points[f] for f in order]).reshape(-1, 2))
    found = _solutions_and_labels_of(m, joints)  # all samples at once (each point's own values)
    counted = np.atleast_1d(solution_count(m, joints))
    cells = []
    for f, joint, (count, plus, minus), by_count in zip(order, joints, found, counted, strict=True):
        face, point = faces[f], points[f]
        neigh = sorted(
            {
                (new[face_of[h ^ 1]], edges[h // 2][3])
                for h in face["halfedges"]
                if face_of[h ^ 1] in new and face_of[h ^ 1] != f
            }
        )
        if any(edges[h // 2][3] == "boundary" for h in face["halfedges"]):
            neigh.append((None, "boundary"))
        cells.append(
            Cell(
                count=int(by_count),
                labels=plus,
                labels_minus=minus,
                sample=joint.copy(),
                position=point,
                area=float(face["area"]),
                bounded=not reach[f],
                neighbours=tuple(neigh),
                boundary=(face["outer"], *face["holes"]),
            )
        )
        doubt = _count_in_doubt(m, joint)
        if count != cells[-1].count and not doubt:  # a sample within rounding of S1 or S2
            raise _Unresolved("a sample point is within rounding of S1 or S2")
        if doubt:
            certain = _certified_count(m, joint)
            if certain != count or certain != cells[-1].count:
                # double precision is wrong there: the count and labels of the 60-digit roots
                certain, plus, minus = _certified_solutions(m, joint)
                cells[-1] = replace(cells[-1], count=certain, labels=plus, labels_minus=minus)
    return cells


# ------------------------------------------------------------------ levels too close to a degenerate one
class _Unresolved(ValueError):
    """The cells of a level are not resolved in floating point (a cell thinner than rounding)."""


_RETRIES = 12  # levels tried, moving away from the degenerate one, to name one that works


def _unresolved(cells, by_labels):
    """Whether computed cells break the structure of :func:`check_cell_structure`, or have no area.

    Without ``by_labels`` only the counts' part holds (the rest of :math:`C` can run through
    a cell): every cell has one label per solution of each aspect, and across :math:`S_2`
    the count changes by 2, across :math:`S_1` by 4.
    """
    if len(cells) == 1 and cells[0].neighbours in ((), ((None, "boundary"),)):  # no curve: nothing to resolve
        return cells[0].count != 2 * len(cells[0].labels)
    if any(not c.area > 0 or c.count != 2 * len(c.labels) or c.labels_minus != c.labels for c in cells):
        return True  # a sample within rounding of S1 or S2 (a solution of no aspect)
    if by_labels:
        return bool(check_cell_structure(cells))
    step = {"S1": 4, "S2": 2}
    return any(
        abs(cells[j].count - c.count) != step[s] for c in cells for j, s in c.neighbours if j is not None
    )


def _resolved_or_none(compute, level, by_labels):
    """The cells at ``level`` if they are resolved (:func:`_unresolved`, after
    :func:`_without_slivers`), else None."""
    try:
        cells = compute(level)
    except _Unresolved:
        return None
    if _unresolved(cells, by_labels):
        cells = _without_slivers(cells, by_labels)
    return None if cells is None or _unresolved(cells, by_labels) else cells


RESOLUTION = 1e-18  # cells of less area than this fraction of the window's are below resolution


def _without_slivers(cells, by_labels):
    r"""The cells with those below resolution that break the structure merged into a neighbour.

    A cell of area below ``RESOLUTION`` times the total (a width of about
    :math:`10^{-9}` of the drawing over its whole length, or a triangle of sides
    :math:`10^{-9}`) is not resolved by the curves' vertices in double precision, nor is the
    count at its sample (e.g. a sliver between :math:`S_2` and :math:`C` next to a cusp, where
    (9) has a near-triple root). Each such cell whose count or labels break the structure
    (:func:`_unresolved`) is merged, smallest first, into the neighbour that leaves the
    fewest violations (the arc between them removed; the area added; the sample, position
    and boundary of the neighbour kept). None if no merge removes the violations.
    """
    total = sum(c.area for c in cells)
    for _ in range(len(cells)):  # each round removes one cell
        if not _unresolved(cells, by_labels):
            return cells
        tiny = sorted(
            (i for i, c in enumerate(cells) if c.bounded and abs(c.area) < RESOLUTION * total),
            key=lambda i: cells[i].area,
        )
        bad = [i for i in tiny if _unresolved([_alone(cells, i)], by_labels) or _breaks(cells, i, by_labels)]
        if not bad:
            return None
        i = bad[0]
        options = [_merged(cells, i, j) for j in sorted({j for j, _ in cells[i].neighbours if j is not None})]
        if not options:
            return None
        cells = min(options, key=lambda cs: _violations(cs, by_labels))
    return cells


def _alone(cells, i):
    """Cell ``i`` with no neighbours (its own part of the structure)."""
    return replace(cells[i], neighbours=())


def _breaks(cells, i, by_labels):
    """Whether a neighbour relation of cell ``i`` breaks the structure."""
    sub = [
        replace(c, neighbours=tuple(n for n in c.neighbours if k == i or n[0] == i))
        for k, c in enumerate(cells)
    ]
    return _violations(sub, by_labels) > 0


def _violations(cells, by_labels):
    """The number of violations of the structure (:func:`_unresolved`)."""
    bad = sum(
        1 for c in cells if not c.area > 0 or c.count != 2 * len(c.labels) or c.labels_minus != c.labels
    )
    if by_labels:
        return bad + len(check_cell_structure(cells))
    step = {"S1": 4, "S2": 2, "C": 0}
    return bad + sum(
        1
        for c in cells
        for j, s in c.neighbours
        if j is not None and abs(cells[j].count - c.count) != step[s]
    )


def _merged(cells, i, j):
    """The cells with cell ``i`` merged into its neighbour ``j`` (indices renumbered)."""

    def index(k):
        k = j if k == i else k
        return k - (k > i)

    out = []
    for k, c in enumerate(cells):
        if k == i:
            continue
        neigh = set(c.neighbours) | (set(cells[i].neighbours) if k == j else set())
        edge = [(None, "boundary")] if (None, "boundary") in neigh else []
        neigh = tuple(
            sorted({(index(n), s) for n, s in neigh if n is not None and index(n) != index(k)}) + edge
        )
        area = c.area + (cells[i].area if k == j else 0.0)
        out.append(replace(c, neighbours=neigh, area=area))
    return out


def _refuse(name, level, near, kind, compute, by_labels, fallback=(), shortest=None):
    r"""ValueError: the level is too close to the degenerate level ``near``; the nearest one that works.

    Levels are tried in order of their distance to ``level``: ``near`` itself (a degenerate
    level is handled exactly), then :math:`near \pm 4^j\,(level - near)`, at most
    ``_RETRIES`` of them; then the levels ``fallback`` (far from every degenerate one), nearest
    first.
    """
    gap = level - near if level != near else 1e-6 * max(abs(near), 1e-300)
    tries = [near] + [near + sign * gap * 4.0**j for j in range(1, _RETRIES) for sign in (1, -1)]
    tries = sorted((t for t in tries if t > 0 and t != level), key=lambda t: abs(t - level))[:_RETRIES]
    tries += sorted(
        (float(t) for t in fallback if t > 0 and t != level), key=lambda t: abs(np.log(t / level))
    )
    works = next((t for t in tries if _resolved_or_none(compute, t, by_labels) is not None), None)
    advice = f"; the nearest level that works is {name} = {works!r}" if works is not None else ""
    where = f"the {kind} {near!r}" if near != level else f"a {kind}"
    short = f" (its shortest arc is {shortest:.1e} of the drawing's size)" if shortest is not None else ""
    raise ValueError(
        f"{name} = {level!r} is too close to {where}: the cells there (near a cusp on S2, "
        f"an arc end of S1, a tangency) could not be determined{short}{advice}"
    )


def _shortest_arc(branches, exact, fallback):
    """The shortest edge of the arrangement (its reach from its start), over the window's diagonal."""
    if not branches:
        return None
    edges, _, _, window = arrangement(branches, fallback, exact)
    reach = min(float(np.max(np.hypot(*(e[2] - e[2][0]).T))) for e in edges) if edges else None
    return None if reach is None else reach / float(np.hypot(*np.ptp(window, axis=0)))


@takes_manipulator
def slice_cells(m, rho1_sq, by_labels=True):
    r"""The cells of the slice :math:`\rho_1^2 = c` of the joint space, in the :math:`(\rho_2^2, \rho_3^2)` plane.

    The curves (Section III, Figures 5, 6):

    * :math:`S_1`: the curve :math:`C` shifted, :math:`c + 4\Phi(\psi, r_\Gamma(\psi))`
      (equations (7)-(8), (11)), for the :math:`\psi` with :math:`4r_\Gamma(\psi)^2 \le c`
      (where :math:`g` of (4) is real). Its arcs end on :math:`S_2`, tangentially, at
      :math:`4r_\Gamma^2 = c`; its cusps are those of :math:`C` with
      :math:`4r_\mathrm{cusp}^2 < c` (Section IV: 0, 1, 2, 3 of them as :math:`c` passes
      :math:`\beta_1, \beta_2, \beta_3`).
    * :math:`S_2`: the closed curve :math:`\psi \mapsto (\rho_2^2, \rho_3^2)` of the pose
      :math:`(\psi, \sqrt c/2, 0)`, :math:`\psi \in [0, 2\pi)` (equations (15)-(17); the
      identification :math:`(\psi, r, g) = (\psi + \pi, -r, -g)` makes :math:`r = -\sqrt c/2`
      the same curve).
    * ``"C"`` (with ``by_labels``): the rest of :math:`c + 4C`, where the labels change without
      a singularity (module docstring).

    The joint space is the quadrant :math:`\rho_2^2 \ge 0, \rho_3^2 \ge 0` (no leg has a
    negative squared length). The window is the box around the curves widened by a tenth
    of its larger side on each side, cut by the lines :math:`\rho_2^2 = 0` and
    :math:`\rho_3^2 = 0` (neighbour surface ``"boundary"``); the cells are the connected
    regions of that polygon cut by the curves (two regions that meet only through negative
    :math:`\rho_i^2` are two cells), the outer cell (``bounded`` False) the one that reaches
    the window's edge, and the areas of all cells add up to the polygon's area.
    :math:`S_1` and :math:`S_2` are images of real poses, so they stay in the quadrant; where
    :math:`r = a_i` on :math:`S_2` it touches the line :math:`\rho_i^2 = 4(r - a_i)^2 = 0`
    (a vertex of both, where two cells meet at a point); the rest of :math:`C` (no real
    :math:`g`) leaves the quadrant and crosses the lines.

    Exact: every vertex (module docstring); the arcs between are polylines.

    Degenerate slices. :math:`S_1` is never empty for :math:`c > 0`: :math:`r_\Gamma(\pm\pi/2) = 0`,
    so a neighbourhood of that point of :math:`C` is always in the slice; below :math:`\beta_1`
    its arcs simply have no cusp. At :math:`c = \beta_i` the cusp lies on :math:`S_2` and is the
    end of its arc (the small cell it bounds just above :math:`\beta_i` has shrunk to a
    point). Where the maximum of :math:`4r_\Gamma^2` on an arc equals :math:`c` the arc touches
    :math:`S_2` without ending; that point is a vertex of both curves.
    The cells are checked before they are returned (module docstring). Within ``AT_CUSP``
    of a bifurcation value (an arc end that near its cusp) the cells are those of the
    bifurcation value itself, without the cell below rounding that shrinks to the cusp there
    (module docstring, which says what the cells are at :math:`c = \beta_i`).

    The labels change across the whole of :math:`C`, not only :math:`S_1`; with
    ``by_labels`` the rest of :math:`C` cuts the cells too (neighbour surface ``"C"``).

    Parameters
    ----------
    m : Manipulator
    rho1_sq : float
        :math:`c > 0`, within ``LEVELS`` times ``length_scale(m)**2`` (1e-10 to 1e10 of it).
    by_labels : bool
        Cut the cells by the rest of :math:`C` too, so that the labels are constant in each.

    Returns
    -------
    list of Cell
        The outer cell first, then the bounded ones by decreasing area.

    Raises
    ------
    ValueError
        ``rho1_sq`` not positive or outside the range above (the message gives the range), or
        too close to a bifurcation value for the cells to be determined (the message names the
        nearest level that works).
    TypeError
        ``rho1_sq`` not a real number, ``by_labels`` not a bool, ``m`` not a Manipulator.

    Examples
    --------
    The slice :math:`\rho_1^2 = 4` of the paper's example (above :math:`\beta_3 = 2`, Figure 6):
    cells with 0, 2 and 6 solutions. The six-solution cell is the inside of :math:`4 + 4C`,
    four times the hypocycloid :math:`C` of area :math:`\pi/4`: area :math:`16 \cdot \pi/4 = 4\pi`.

    >>> import numpy as np
    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.cells import slice_cells
    >>> cells = slice_cells(Manipulator(1, 0, 1), 4.0)
    >>> sorted({(cell.count, cell.labels) for cell in cells})
    [(0, ()), (2, (0,)), (6, (1, 2, 3))]
    >>> six = next(cell for cell in cells if cell.count == 6)
    >>> round(six.area / np.pi, 6)
    4.0

    The joint space ends at the lines :math:`\rho_2^2 = 0` and :math:`\rho_3^2 = 0`: besides the
    outer one, a 0-solution cell lies by the corner, between :math:`S_2` and those lines
    (neighbour ``"boundary"``):

    >>> sum(cell.count == 0 for cell in cells)
    2
    """
    by_labels = flag("by_labels", by_labels)
    c = finite_scalar("rho1_sq", rho1_sq)
    if c <= 0:
        raise ValueError(f"rho1_sq must be positive: the slice rho1^2 = {c:g} has no cells to speak of")
    c = level("rho1_sq", rho1_sq, LEVELS[1], length_scale(m), "length_scale(m)", LEVELS[0], LEVEL_FLOOR)
    cells = _resolved_or_none(lambda x: _slice_cells_at(m, x, by_labels), c, by_labels)
    if cells is None:  # the meets with the boundary joined by their points (with_domain)
        cells = _resolved_or_none(lambda x: _slice_cells_at(m, x, by_labels, True), c, by_labels)
    if cells is None:  # a cell below resolution next to a cusp, farther than AT_CUSP from it
        cells = _small_cells_at_cusps(m, c, by_labels)
    if cells is None:
        beta = np.asarray(m.bifurcation_values(), dtype=float)
        beta = beta[beta > 0] if np.any(beta > 0) else np.array([c])
        near = float(beta[np.argmin(np.abs(np.log(beta / c)))])
        # far from them: the geometric middles of the intervals they cut, and twice the largest
        spread = np.sort(beta)
        far = [*np.sqrt(spread[:-1] * spread[1:]), 2.0 * spread[-1]]
        branches, exact = slice_curves(m, c, by_labels)
        shortest = _shortest_arc(branches, exact, [[0.0, 0.0], [c, c]])
        _refuse(
            "rho1_sq",
            c,
            near,
            "bifurcation value",
            lambda x: _slice_cells_at(m, x, by_labels),
            by_labels,
            far,
            shortest,
        )
    return cells


def _small_cells_at_cusps(m, c, by_labels):
    r"""The cells of a slice whose cells below resolution break the structure, with the arc ends
    next to a cusp put at it; None where that does not resolve them.

    Next to a bifurcation value the cell between a cusp, the end of its arc and a crossing of
    :math:`S_2` (module docstring) is below resolution while the arc end is farther than
    ``AT_CUSP`` from the cusp where the cusp is sharp against the size of :math:`C` (thin
    triangles: an arc end 1.5e-8 of :math:`C` from its cusp bounds a cell of 3e-23 of the window
    in :math:`b, d, h = 1.56, -0.53, -0.0084`, 1e-4 above :math:`\beta_2`). There the slice is
    computed again with the arc ends within ``SMALL_CELL_AT_CUSP`` (1e-6) of the size of
    :math:`C` from a cusp put at it (the cells of the level as at :math:`\beta_i`, without the
    small cells). It is kept only if it passes every check and what it leaves out is below
    resolution: the region where it differs from the slice (bounded by the pieces of
    :math:`S_1` and :math:`S_2` about each arc end moved, the crossings dropped with it:
    :func:`symmetric3rpr._cell_curves.moved_end_regions`) has an area under ``RESOLUTION`` of the
    total (:func:`symmetric3rpr._arrangement.hull_area_bound`, an upper bound), so that no cell
    above resolution is dropped, and the cells elsewhere are those of the slice. Where the
    first computation has cells, its cells not below resolution must also be the retry's not below
    resolution (the same counts, labels and reach, areas within ``1e-9`` of the total, the tiling's
    tolerance). Where it has none below resolution, or none at all (the order of the curves at
    the arc end, next to the cusp, below rounding: "an arc has the same cell on both sides"), the
    bound alone decides.
    """
    try:
        first = _slice_cells_at(m, c, by_labels)
    except _Unresolved:
        first = None
    regions = moved_end_regions(m, c, by_labels, SMALL_CELL_AT_CUSP)
    if not regions:  # nothing moved beyond AT_CUSP, or a gap closed as well (not bounded)
        return None
    for by_point in (False, True):
        cells = _resolved_or_none(
            lambda x, p=by_point: _slice_cells_at(m, x, by_labels, p, SMALL_CELL_AT_CUSP), c, by_labels
        )
        if cells is None:
            continue
        total = sum(x.area for x in cells)
        if sum(hull_area_bound([points for _, points in r]) for r in regions) >= RESOLUTION * total:
            return None

        kept = [] if first is None else _above_resolution(first, total)
        if (
            first is None
            or len(kept) == len(first)
            or _same_cells(kept, _above_resolution(cells, total), 1e-9 * total)
        ):
            return cells
    return None


def _above_resolution(cells, total):
    """The cells but the bounded ones of area under ``RESOLUTION`` of ``total``."""
    return [x for x in cells if not (x.bounded and x.area < RESOLUTION * total)]


def _same_cells(a, b, tol):
    """Whether two lists of cells have the same counts, labels and reach, and areas within ``tol``."""

    def key(x):
        return (x.count, x.labels, x.labels_minus, x.bounded)

    a, b = sorted(a, key=lambda x: (key(x), x.area)), sorted(b, key=lambda x: (key(x), x.area))
    return len(a) == len(b) and all(
        key(x) == key(y) and abs(x.area - y.area) <= tol for x, y in zip(a, b, strict=True)
    )


def _slice_cells_at(m, c, by_labels, by_point=False, at_cusp=None):
    """:func:`slice_cells` without the check that they are resolved (``by_point``: of
    :func:`with_domain`; ``at_cusp``: of :func:`symmetric3rpr._cell_curves.slice_curves`)."""
    branches, exact = slice_curves(m, c, by_labels, at_cusp)

    def to_joint(xy):
        return np.concatenate([np.full(xy.shape[:-1] + (1,), c), xy], axis=-1)

    # the quadrant rho2^2 >= 0, rho3^2 >= 0
    branches, exact, polygon = with_domain(
        branches, exact, [((1.0, 0.0), 0.0), ((0.0, 1.0), 0.0)], [[0.0, 0.0], [c, c]], by_point
    )
    return _cells(m, branches, to_joint, exact, polygon)


@takes_manipulator
def section_cells(m, nu, by_labels=True):
    r"""The cells of the section :math:`\nu = \rho_1^2 + \rho_2^2 + \rho_3^2 = k`, in the :math:`(\delta_2, \delta_3)` plane.

    The curves (Section V, Figure 8): :math:`S_1` is the part of :math:`C` (equation (12))
    where :math:`4r_\Gamma^2 \le \rho_1^2 = (k - 4(\delta_2 + \delta_3))/3`; :math:`S_2` the
    points :math:`\Phi(\psi, r_\pm)` of :func:`symmetric3rpr.surfaces.s2_section_r`
    (as drawn by :func:`symmetric3rpr.surfaces.nu_section`), one closed curve. Below the
    lowest :math:`\nu` (:func:`symmetric3rpr.surfaces.lowest_nu`) there is no pose, and one
    cell with no solution. The joint space is the triangle where :math:`\rho_1^2, \rho_2^2,
    \rho_3^2 \ge 0`, corners :math:`(0, k/4)`, :math:`(k/4, 0)`, :math:`(-k/4, -k/4)`; the
    window (the box around the curves, widened by a tenth) cuts it, and the cells are the
    regions of that polygon, the boundary, the cut by the rest of :math:`C` (``"C"``) and
    the check before returning as in :func:`slice_cells`; the cells that reach the window's
    edge come first (``bounded`` False; none when the triangle lies inside the window), then
    the others by decreasing area. Below the lowest :math:`\nu` the one cell is the whole
    triangle. A point
    of the section is the joint point with :math:`\rho_1^2` as above and
    :math:`\rho_i^2 = \rho_1^2 + 4\delta_i`.

    Exact as in :func:`slice_cells`: the vertices (module docstring) are zeros of closed-form functions along :math:`C` and
    :math:`S_2`, bracketed on a sampling (with every local extremum) and bisected to rounding;
    a tangency of two curves is one vertex, located to about the square root of the
    rounding. A section that fails the check (just above the lowest :math:`\nu`, or at a
    tangency of the curves) is refused, naming the nearest level that works. For :math:`d = 0`,
    :math:`h = \pm b` (the paper's example) next to :math:`\nu = 4b^2`, where half of
    :math:`S_2` runs along the edge :math:`\rho_1^2 = 0`: within ``NEAR_EDGE`` (:math:`4\times10^{-13}`,
    relative) the cells are those of :math:`4b^2`, those between that half and the edge (below
    ``RESOLUTION``) dropped; from ``EDGE_RESOLVED`` (:math:`5\times10^{-8}`) on they are resolved
    (below ``EDGE_WINDOW``, :math:`10^{-3}`, with the meets joined to the level's own scale, and
    below ``EDGE_CHART``, :math:`5\times10^{-7}`, in the chart :math:`(\rho_3^2, \rho_1^2)`, refused
    where their shape is not that of :math:`4b^2(1 \pm` ``EDGE_WINDOW``));
    between, the section is refused (module docstring).

    Parameters
    ----------
    m : Manipulator
    nu : float
        The level :math:`k > 0` of the section, at most ``LEVELS[1] * length_scale(m)**2``; below
        the lowest :math:`\nu` or at least ``LEVELS[0] * length_scale(m)**2`` (both hold but for
        thin triangles: their sections between are refused, :func:`_below_resolution`).
    by_labels : bool
        As in :func:`slice_cells`: cut the cells by the rest of :math:`C` too.

    Returns
    -------
    list of Cell
        In the order of :func:`slice_cells` (the unbounded cell first).

    Raises
    ------
    ValueError
        ``nu`` not positive or outside the range above (the message gives the range), or a
        section whose cells could not be determined (the message names the nearest level that
        works).
    TypeError
        ``nu`` not a real number, ``by_labels`` not a bool, ``m`` not a Manipulator.

    Examples
    --------
    The section :math:`\nu = 8` of the paper's plan (Figure 11): the six-solution cell is the
    inside of the hypocycloid :math:`C`, of area :math:`\pi/4`; its
    labels, as in the slice above:

    >>> import math
    >>> from symmetric3rpr import Manipulator
    >>> from symmetric3rpr.cells import section_cells
    >>> (six,) = [cell for cell in section_cells(Manipulator(1, 0, 1), 8.0) if cell.count == 6]
    >>> six.labels, round(six.area / math.pi, 6)
    ((1, 2, 3), 0.25)
    """
    by_labels = flag("by_labels", by_labels)
    k = finite_scalar("nu", nu)
    if k <= 0:
        raise ValueError(f"nu must be positive: the section nu = {k:g} has no cells to speak of")
    k = level("nu", nu, LEVELS[1], length_scale(m), "length_scale(m)")
    _below_resolution(m, k)
    window = _edge_window(m, k)  # next to nu0 = 4 b^2 of d = 0, h = +-b, or of a geometry near it
    if window is not None:
        cells = _next_to_the_edge_level(m, k, *window, by_labels)
        if cells is None:
            _refuse_next_to_the_edge_level(m, k, *window, by_labels)
        return cells
    cells = _section_or_none(m, k, by_labels)
    if cells is None:
        low = float(lowest_nu(m))  # the section that is one point
        near, kind = (low, "lowest nu") if abs(k / low - 1.0) < 0.1 else (k, "degenerate section")
        # then levels farther away (1 % to a factor 2), and above the lowest nu (the section's
        # degenerate levels are isolated: one of them is far from all)
        fallback = [k * f for f in (0.99, 1.01, 0.95, 1.05, 0.8, 1.25, 0.5, 2.0)] + [low * 1.5, low * 3.0]
        fallback = [f for f in fallback if f <= LEVELS[1] * length_scale(m) ** 2]
        _refuse("nu", k, near, kind, lambda x: _section_cells_at(m, x, by_labels), by_labels, fallback)
    return cells


def _below_resolution(m, k):
    r"""ValueError for a section with poses below ``LEVELS[0] * length_scale(m)**2``.

    The curve :math:`C` of a section does not depend on its level, the triangle does (its side
    :math:`k/4`); :math:`C` is about :math:`10^{-3}` to :math:`10^{-1}` of ``length_scale(m)**2``
    across. Only a thin triangle has sections with poses (above :func:`lowest_nu`) below
    ``LEVELS[0]`` of it (``length_scale`` grows like :math:`1/h`): there the triangle is under about
    :math:`10^{-8}` of :math:`C`, below the tolerances of the vertices along it, and its cells were
    once returned wrong (:math:`b, d, h = 1, -0.5, 10^{-3}`, 1.5 times the lowest :math:`\nu`: one
    cell of no solution, where a raster of counts finds 2 and 4 in more than half the triangle).
    Below the lowest :math:`\nu` (no pose, one cell) every level is resolved.
    """
    least = LEVELS[0] * length_scale(m) ** 2
    if k < least:
        bottom = float(lowest_nu(m))
        if k >= bottom:
            raise ValueError(
                f"nu must be below the lowest nu = {bottom!r} (no pose: one cell) or at least "
                f"{LEVELS[0]:g} * length_scale(m)^2 = {least:.6g} (the range where the computation is "
                f"resolved in floating point: below, the triangle is under about 1e-8 of the size of C), "
                f"got nu = {k!r}"
            )


THIN_JOIN = 1e-8  # the joins of a thin triangle's section with the labels' cuts, tried last (of the triangle)


def _section_or_none(m, k, by_labels):
    r"""The cells of a section if resolved, first as they are, then with the meets with the
    boundary joined by their points (:func:`with_domain`); else None.

    Last, for a section with the labels' cuts under :math:`10^{-3}` of :math:`C` (a thin
    triangle's), with the meets joined within ``THIN_JOIN`` of the triangle
    (:func:`_cell_curves.section_reach`) and the touching points of :math:`S_2` on the lines
    located as simple zeros (``join`` of :func:`_section_cells_at`): the ordinary joins,
    :math:`10^{-7}` of the triangle, joined a crossing of :math:`C` with a line to the arc end of
    :math:`S_1` :math:`5\times10^{-12}` from it (:math:`7\times10^{-8}` of the triangle) next to a
    corner where :math:`S_2` touches both lines, and the cells leaked across the boundary (module
    docstring, "Thin triangles' sections").
    """
    cells = _resolved_or_none(lambda x: _section_cells_at(m, x, by_labels), k, by_labels)
    if cells is None:
        cells = _resolved_or_none(lambda x: _section_cells_at(m, x, by_labels, True), k, by_labels)
    if cells is None and by_labels and _thin_section(m, k):
        for by_point in (False, True):
            cells = _resolved_or_none(
                lambda x, p=by_point: _section_cells_at(
                    m, x, by_labels, p, join=(THIN_JOIN * section_reach(x), 1e-7, 1e-9)
                ),
                k,
                by_labels,
            )
            if cells is not None:
                break
    return cells


def _thin_section(m, k):
    """Whether the section's triangle is under 1e-3 of the size of :math:`C` (a thin triangle's)."""
    psi = np.pi * (np.arange(181) / 180 - 0.5)
    c = m.deltas(psi, critical_r(m, psi))
    c = c[np.all(np.isfinite(c), axis=-1)]
    return len(c) > 0 and section_reach(k) < 1e-3 * float(np.hypot(*np.ptp(c, axis=0)))


def _edge_joins(eps):
    r"""The tolerances (relative to the level) within which meets are one vertex next to the edge level.

    Between the :math:`|\varepsilon|^3/4` that separates an arc end of :math:`S_1` from the
    touching point of :math:`S_2` next to it (one vertex) and the :math:`|\varepsilon|^{3/2}/2`
    times :math:`b^2 = k/4` between the crossings of :math:`C` with the edge and with the middle
    pass of :math:`S_2` (kept apart): a quarter of the latter, :math:`|\varepsilon|^{3/2}/32`,
    else :math:`\varepsilon^2`. The first joins the arc end and the touching point next to
    each corner in every case tried (with the second, one of them was sometimes kept apart, by
    an arc of :math:`S_2` below rounding, 13 roundings of the drawing at :math:`2\times10^{-5}`,
    along which the corner's cell then met the cell between the passes).
    """
    return (eps**1.5 / 32.0, eps * eps)


def _edge_window(m, k):
    r"""``(nu0, True)`` where the section ``k`` is next to the edge level and not taken as it, else None.

    The family :math:`d = 0`, :math:`h = \pm b` and the geometries whose
    :math:`4(a_2^2 + a_3^2)` varies by at most ``NEAR_FAMILY_WIDE`` (:math:`6.7\times10^{-4}`) of
    its mean :math:`\nu_0` (:func:`edge_level`), within ``EDGE_WINDOW`` of it (but for ``NEAR_EDGE``
    of the family's): :func:`_next_to_the_edge_level`, which refuses those closer than
    :func:`_resolved_from`. (Before, those varying by more than :math:`2.2\times10^{-6}`, at most
    :math:`10^{-4}`, were refused within :math:`10^{-4}` of :math:`\nu_0` and computed as any
    section beyond, which returned wrong cells at 3.1 times the variation: ``NEAR_FAMILY_RATIO``.)
    """
    edge = edge_level(m, NEAR_FAMILY_WIDE)
    if edge is None:
        return None
    near = edge_level(m) is not None and near_edge_level(edge, k)
    return (edge, True) if abs(k - edge) < EDGE_WINDOW * edge * (1.0 - 1e-9) and not near else None


def _edge_distance(m, eps):
    r"""The distance (relative to :math:`\nu_0`) that scales the joins of :func:`_edge_joins` at :math:`|\varepsilon|` = ``eps``.

    ``eps`` for the family and within ``NEAR_FAMILY_CLOSE`` of it; for another geometry next to it
    :math:`|\varepsilon| - v/2` (:math:`v` of :func:`_edge_variation`), the least distance of the
    level from :math:`4(a_2^2 + a_3^2)` over the angle (to first order): at the middle of the edge,
    where that is farthest from its mean (:math:`\psi = \pm\pi/4` for :math:`h = \pm b`), the
    middle pass of :math:`S_2` (:math:`\varepsilon > 0`) or the gap between its first and last
    passes (:math:`\varepsilon < 0`) is that of the family at this distance, not at
    :math:`\varepsilon`, and so are the crossings of :math:`C` with it; joined to
    :math:`\varepsilon`, the region of no solution under the middle pass came back held by no cell
    at 1.2 to 1.32 times :math:`v` with the labels' cuts (``NEAR_FAMILY_RATIO``'s figures). At least
    a tenth of ``eps`` (the levels within :math:`0.55v`, refused, tried by a benchmark only).
    """
    if edge_level(m, NEAR_FAMILY_CLOSE) is not None:
        return eps
    return max(eps - 0.5 * _edge_variation(m), 0.1 * eps)


def _edge_variation(m):
    r"""The variation of :math:`4(a_2^2 + a_3^2)` over the angle relative to its mean (as :func:`edge_level` samples it)."""
    a2, a3 = m.axis_offsets(np.linspace(-np.pi / 2, np.pi / 2, 181))
    four = 4.0 * (a2 * a2 + a3 * a3)
    return float(np.ptp(four) / np.mean(four))


def _next_to_the_edge_level(m, k, edge, fine, by_labels):
    r"""The cells of a section next to :func:`edge_level` (:func:`_edge_window`), or None where not resolved.

    Resolved where ``fine``, from :func:`_resolved_from` of it on (module docstring): the meets
    of the curves with the boundary within :math:`qk` of each other (and within :math:`q` of
    their curve's period) are one vertex (:func:`with_domain`), :math:`q` of
    :func:`_edge_joins` at :func:`_edge_distance` (:math:`|\varepsilon|`, for a geometry next to
    the family not within ``NEAR_FAMILY_CLOSE`` of it :math:`|\varepsilon| - v/2`), and a meet is kept within a hundredth of :math:`\varepsilon^2` of an end
    of its edge; the touching points of :math:`S_2` on the lines and its self-crossings are found
    precisely (``precise`` of :func:`section_curves`, :func:`s2_touches`). The ordinary
    :math:`10^{-7}` of the drawing joins the crossings of :math:`C` with the edge and with the
    middle pass of :math:`S_2` (in a small manipulator, :math:`b = 10^{-3}`, even at
    :math:`10^{-4}` while the window's margin had an absolute floor), and no touching point of
    :math:`S_2` is kept nearer a corner than :math:`10^{-9}` of the edge (the one next to each
    corner is about :math:`\varepsilon^2 b^2` from it, :math:`\varepsilon^2/4` of the edge).
    Below ``EDGE_CHART``, for the family, the cells are built in the chart
    :math:`(\rho_3^2, \rho_1^2)` (:func:`_section_cells_in_chart`), and kept only with the shape
    (:func:`_shape`) of the level :math:`\nu_0(1 \pm` ``EDGE_WINDOW``) on the same side, which every
    level resolved has (tests/test_cells.py): the wrong cells the chart returns closer than
    ``EDGE_RESOLVED`` (the cell under the middle pass lost) have another.
    """
    eps = abs(k / edge - 1.0)
    if not fine or eps < _resolved_from(m) * (1.0 - 1e-6):  # a level at the bound, to its rounding
        return None
    chart = edge_level(m) is not None and eps < EDGE_CHART * (1.0 - 1e-9)  # the family only
    far = None
    for q in _edge_joins(_edge_distance(m, eps)):
        cells = _resolved_or_none(
            lambda x, q=q: _section_cells_at(m, x, by_labels, join=(q * x, q, 1e-2 * eps * eps), chart=chart),
            k,
            by_labels,
        )
        if cells is not None and chart:  # the shape of the level at EDGE_WINDOW on the same side
            if far is None:
                far = _section_or_none(m, edge * (1.0 + np.copysign(EDGE_WINDOW, k - edge)), by_labels)
            if far is None or _shape(cells) != _shape(far):
                continue
        if cells is not None:
            return cells
    return None


def _shape(cells):
    """The cells' counts, labels, how many neighbour cells each has and whether it is on the boundary, sorted."""
    return sorted(
        (c.count, c.labels, sum(j is not None for j, _ in c.neighbours), c.neighbours[-1][0] is None)
        for c in cells
    )


def _resolved_from(m):
    r"""Where the sections next to the edge level are resolved from (relative): ``EDGE_RESOLVED``
    (:math:`5\times10^{-8}`) for the family :math:`d = 0`, :math:`h = \pm b`, ``EDGE_CHART``
    (:math:`5\times10^{-7}`) for the geometries whose :math:`4(a_2^2 + a_3^2)` varies by at most
    ``NEAR_FAMILY_CLOSE`` (:math:`2.5\times10^{-8}`) of its mean, and for the other geometries
    next to it ``NEAR_FAMILY_RATIO`` (1.5) times that variation (:func:`_edge_variation`), at least
    ``EDGE_CHART`` (:math:`2\times10^{-5}` before, for a variation up to :math:`2.2\times10^{-6}`)."""
    if edge_level(m) is not None:
        return EDGE_RESOLVED
    if edge_level(m, NEAR_FAMILY_CLOSE) is not None:
        return EDGE_CHART
    return max(EDGE_CHART, NEAR_FAMILY_RATIO * _edge_variation(m))


def _refuse_next_to_the_edge_level(m, k, edge, fine, by_labels):
    r"""ValueError: a section next to :func:`edge_level` (:func:`_edge_window`) whose cells are not resolved.

    Below :func:`_resolved_from` the cells next
    to the corners of the triangle are not resolved in double precision (module docstring); with
    the ordinary tolerances, from :math:`7\times10^{-5}` down they were once returned wrong (two
    cells of no solution joined through the layer under :math:`S_2`, or the piece of it between
    the crossings of :math:`C` lost), and so were those of geometries within :math:`10^{-6}` of
    :math:`d = 0`, :math:`h = b`. The nearest of the levels
    :math:`\nu_0(1 \pm \texttt{NEAR\_EDGE}/2)` (for :math:`d = 0`, :math:`h = \pm b`
    exactly), :math:`\nu_0(1 \pm 2\,\texttt{EDGE\_RESOLVED})` (for a geometry next
    to the family ``NEAR_FAMILY_RATIO`` times its variation, but within ``NEAR_FAMILY_CLOSE`` of it:
    :func:`_resolved_from`),
    :math:`\nu_0(1 \pm 2\times10^{-4})` and :math:`\nu_0(1 \pm 10^{-2})` whose cells are
    resolved is named.
    """
    factors = ([NEAR_EDGE / 2.0] if edge_level(m) is not None else []) + (
        [2.0 * _resolved_from(m)] if fine else []
    )
    factors += [2e-4, 1e-2]
    tries = [edge * (1.0 + sign * f) for f in factors for sign in (1.0, -1.0)]
    tries.sort(key=lambda t: abs(t - k))

    def works(t):
        window = _edge_window(m, t)
        if window is not None:
            return _next_to_the_edge_level(m, t, *window, by_labels) is not None
        return _section_or_none(m, t, by_labels) is not None

    found = next((t for t in tries if works(t)), None)
    advice = f"; the nearest level that works is nu = {found!r}" if found is not None else ""
    where = (
        f"within {EDGE_WINDOW:g} of it (relative) they are resolved from {EDGE_RESOLVED:g} of it on "
        f"when d = 0, h = +-b (and within {NEAR_EDGE:g} of it), from {EDGE_CHART:g} when 4 (a2^2 + a3^2) "
        f"varies by at most {NEAR_FAMILY_CLOSE:g} of its mean, from {NEAR_FAMILY_RATIO:g} times that variation "
        f"(at least {EDGE_CHART:g}) when it varies by at most {NEAR_FAMILY_WIDE:.2g}"
        if fine
        else "they are not resolved there"
    )
    raise ValueError(
        f"nu = {k!r} is too close to the degenerate section nu = {edge!r} (4 b^2, where half of S2 is, "
        f"or nearly is, the edge rho1^2 = 0): the cells next to the corners of the triangle (an arc end "
        f"of S1 within about |nu / {edge!r} - 1|^3 / 4 of the drawing from a point where S2 touches the "
        f"boundary) could not be determined; {where}{advice}"
    )


def _section_cells_at(m, k, by_labels, by_point=False, join=None, chart=False):
    """:func:`section_cells` without the check that they are resolved (``by_point``: of :func:`with_domain`;
    ``chart``: in the chart of :func:`_section_cells_in_chart`)."""
    if chart:
        return _section_cells_in_chart(m, k, by_labels, join)
    branches, exact = section_curves(m, k, by_labels, join is not None)

    def to_joint(delta):
        return joint_from_nu_delta(k, delta)

    triangle = [[0.0, k / 4], [k / 4, 0.0], [-k / 4, -k / 4]]  # its corners, where two rho_i^2 vanish
    if not branches:  # below the lowest nu: the triangle, no pose in it
        corners = np.array(triangle)[::-1]  # counterclockwise
        centre = corners.mean(axis=0)
        return [
            Cell(
                count=0,
                labels=(),
                labels_minus=(),
                sample=joint_from_nu_delta(k, centre),
                position=centre,
                area=3.0 * k * k / 32.0,
                bounded=True,
                neighbours=((None, "boundary"),),
                boundary=(corners,),
            )
        ]
    # rho_1^2 = (k - 4 (delta2 + delta3)) / 3 and rho_i^2 = rho_1^2 + 4 delta_i nonnegative
    planes = [((-4.0 / 3, -4.0 / 3), k / 3), ((8.0 / 3, -4.0 / 3), k / 3), ((-4.0 / 3, 8.0 / 3), k / 3)]
    refine = None if join is None else s2_touches(m, k, sum(br.surface != "S2" for br in branches))
    branches, exact, polygon = with_domain(branches, exact, planes, triangle, by_point, join, refine)
    return _cells(m, branches, to_joint, exact, polygon)


def _section_cells_in_chart(m, k, by_labels, join):
    r"""The cells of a section of the family next to its edge level, built in the chart
    :math:`(X, Y) = (\rho_3^2, \rho_1^2)` (:func:`edge_chart`) and returned in :math:`(\delta_2, \delta_3)`.

    The chart is affine in :math:`\delta` (:math:`\delta_2 = (k - X - 2Y)/4`,
    :math:`\delta_3 = (X - Y)/4`, Jacobian 3/16): the triangle is :math:`X, Y \ge 0`,
    :math:`X + Y \le k`, the half-planes in the order :math:`\rho_1^2, \rho_2^2, \rho_3^2`; the
    samples are the joint points :math:`(Y, k - X - Y, X)` of the chart's points, the areas
    3/16 of the chart's, the positions and boundaries mapped back to :math:`\delta`. The domain is
    the triangle (:func:`chart_domain`; refused where the window of :func:`with_domain` would not
    hold it). ``join`` as for :func:`with_domain`, its distance in the section's units (doubled
    here: the chart stretches the section by 1.7 to 3.1).
    """
    branches, exact = section_curves(m, k, by_labels, True, 4.0 * m.b * m.b)
    if not branches:
        return _section_cells_at(m, k, by_labels, join=join)
    branches, exact = edge_chart(m, k, branches, exact)

    def to_joint(p):
        p = np.asarray(p, dtype=float)
        x, y = p[..., 0], p[..., 1]
        return np.stack([y, k - x - y, x], axis=-1)

    def to_delta(p):
        p = np.asarray(p, dtype=float)
        x, y = p[..., 0], p[..., 1]
        return np.stack([(k - x - 2.0 * y) / 4.0, (x - y) / 4.0], axis=-1)

    # the window (with_domain's, in delta) holds the whole triangle next to the edge level: the
    # chart's domain is the triangle, its three edges on the lines rho1^2, rho2^2, rho3^2 = 0
    pts = np.concatenate([to_delta(br.func(np.linspace(br.lo, br.hi, 721))) for br in branches])
    lo, hi = pts.min(axis=0), pts.max(axis=0)
    margin = 0.1 * max(float(np.max(hi - lo)), 1e-3 * float(np.max(np.abs(pts))))
    corners = np.array([[0.0, k / 4], [k / 4, 0.0], [-k / 4, -k / 4]])
    if np.any(corners < lo - margin) or np.any(corners > hi + margin):
        raise _Unresolved("the window does not hold the triangle")
    refine = s2_touches(m, k, sum(br.surface != "S2" for br in branches))
    tol, same, apart = join
    branches, exact, polygon = chart_domain(branches, exact, k, (2.0 * tol, same, apart), refine)
    cells = _cells(m, branches, to_joint, exact, polygon)
    return [
        replace(
            c,
            position=to_delta(c.position),
            area=3.0 * c.area / 16.0,
            boundary=tuple(to_delta(ring) for ring in c.boundary),
        )
        for c in cells
    ]


# ------------------------------------------------------------------ the structure
def check_cell_structure(cells):
    r"""The structure the mathematics predicts for a list of cells; the violations found.

    Stated in the module docstring and checked here:

    * every cell has ``count == 2 * len(labels)`` and ``labels_minus == labels``;
    * its labels are ``(0,)`` or none (outside :math:`C`: one root of (9)), or distinct labels
      among 1, 2, 3 (inside :math:`C`), and a cell with 6 solutions has ``(1, 2, 3)``: inside
      :math:`C` each aspect has the three solutions 1, 2, 3 (Section V);
    * across :math:`S_2` the count changes by 2 and the labels by exactly one label, added on
      the side with more solutions (one root of (9) gains its two poses, one per aspect);
    * across :math:`S_1` the count changes by 4, from a cell outside :math:`C` (labels
      ``(0,)`` or none) to one inside (labels among 1, 2, 3): two roots of (9) are born on
      :math:`C` with real :math:`g`;
    * across the rest of :math:`C` (``"C"``) the count does not change, and the labels are
      both none, or ``(0,)`` on one side and one arc label on the other: the two roots born
      there have no real :math:`g`, the one root with real :math:`g` enters :math:`C`;
    * a neighbour across the boundary of the joint space is ``(None, "boundary")``: no cell.

    Parameters
    ----------
    cells : list of Cell

    Returns
    -------
    list of str
        Empty when the structure holds.
    """
    if not isinstance(cells, (list, tuple)) or not all(isinstance(c, Cell) for c in cells):
        raise TypeError(
            f"cells must be a list of Cell records (from slice_cells or section_cells), got {type(cells).__name__}"
        )
    problems = []
    for i, cell in enumerate(cells):
        lab = cell.labels
        if cell.count != 2 * len(lab) or cell.labels_minus != lab:
            problems.append(f"cell {i}: count {cell.count}, labels {lab} and {cell.labels_minus}")
        if not (lab in ((), (0,)) or (set(lab) <= {1, 2, 3} and len(set(lab)) == len(lab))):
            problems.append(f"cell {i}: labels {lab} mix the outside and the inside of C")
        if cell.count == 6 and lab != (1, 2, 3):
            problems.append(f"cell {i}: six solutions with labels {lab}")
        for j, surface in cell.neighbours:
            if surface == "boundary":  # the edge of the joint space: no cell beyond
                if j is not None:
                    problems.append(f"cell {i}: boundary neighbour {j!r}, not None")
                continue
            other = cells[j]
            if (i, surface) not in other.neighbours:
                problems.append(f"cells {i} and {j}: neighbours one way only")
            small, big = sorted((cell, other), key=lambda c: c.count)
            if surface == "S2":
                rest = list(big.labels)
                for v in small.labels:
                    if v in rest:
                        rest.remove(v)
                if big.count - small.count != 2 or len(rest) != 1:
                    problems.append(f"cells {i} and {j} across S2: {small.labels} and {big.labels}")
            elif surface == "S1":
                outside = small.labels in ((), (0,)) and 0 not in big.labels
                if big.count - small.count != 4 or not outside:
                    problems.append(f"cells {i} and {j} across S1: {small.labels} and {big.labels}")
            else:
                pair = sorted((cell.labels, other.labels))
                if cell.count != other.count or not (
                    pair[0] == pair[1] == () or (pair[0] == (0,) and pair[1] in ((1,), (2,), (3,)))
                ):
                    problems.append(f"cells {i} and {j} across C: {cell.labels} and {other.labels}")
    return problems
