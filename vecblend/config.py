"""Every tolerance, limit and default of vecblend, named, in one place."""

from __future__ import annotations

# --- SVG input limits (untrusted XML) -------------------------------------------------
#: Largest SVG file read, in bytes.
MAX_SVG_BYTES = 64 * 1024 * 1024
#: Most elements in one document.
MAX_ELEMENTS = 200_000
#: Most elements drawn once every ``<use>`` is expanded (clones of clones multiply: the
#: SVG form of billion laughs); past it the file is refused.
MAX_EXPANDED = 200_000
#: Largest feature or lattice file (JSON) read, in bytes.
MAX_JSON_BYTES = 16 * 1024 * 1024
#: Largest font file read, in bytes (the big CJK fonts are 20-30 MB).
MAX_FONT_BYTES = 256 * 1024 * 1024
#: Deepest element nesting, counting ``use`` indirections.
MAX_DEPTH = 256
#: Most characters that internal entity expansion may add to a document.
MAX_ENTITY_EXPANSION = 1_000_000
#: Largest coordinate magnitude a drawing may have (in its user space): far beyond any real
#: drawing, small enough that areas, moments and the morph's arithmetic stay finite.
MAX_COORDINATE = 1e100
#: How long ``vecblend batch --scheduler`` tries to reach the scheduler before it gives up.
BATCH_CONNECT_SECONDS = 10
#: a batch's jobs go to the workers up to this many a task (Dask's own cost, a few ms of
#: scheduler and client time a task, is shared by them) ...
BATCH_GROUP = 4
#: ... while every worker thread has at least this many tasks (the last ones leave workers idle)
BATCH_TASKS_PER_THREAD = 8
#: Most path segments in one document (after ``use`` expansion).
MAX_SEGMENTS = 5_000_000

# --- Geometry ---------------------------------------------------------------------------
#: Largest sweep of one cubic approximating an elliptical path arc (radians). A twelfth of
#: a turn (as svgelements and most renderers use) keeps the radial error of the standard
#: approximation near 4e-6 of the radius; a quarter turn would allow 2.7e-4.
ARC_MAX_SWEEP = 3.141592653589793 / 6

# --- Rendering --------------------------------------------------------------------------
#: Largest canvas side rendered, in pixels.
MAX_RENDER_SIDE = 16384
#: Canvas size used when the drawing gives none.
DEFAULT_RENDER_SIZE = 512

# --- Correspondence ---------------------------------------------------------------------
#: Mean perimeter both contours are scaled to before the work model is evaluated; sets
#: the balance of stretching (grows with scale) against bending (does not).
WORK_PERIMETER = 100.0
#: Weight of the travel term (k_d); 0 is the pure Sederberg–Greenwood 1992 model. Set by
#: blend quality on icon pairs (benchmarks/blend_quality.py): knotted frames fall as travel
#: grows up to about 1e3–1e4 times stretching, then level off.
WORK_TRAVEL = 1.0e4
#: Bending stiffness k_b (the paper's constant is 1); 10 measured slightly better with travel.
WORK_BENDING = 10.0
#: Start columns rescored exactly after the divide-and-conquer start search.
WORK_START_CANDIDATES = 4
#: The start search does not divide an interval of start columns whose two ends both
#: estimate more than this times the best estimate so far (inf: every start is estimated,
#: Maes' algorithm itself). With 1.5, on the 110 closed pairs among the 160 single-contour
#: icon pairs of the shared corpus, the answer is as good as without pruning (worse than the exhaustive
#: search's in 2 either way, by at most 0.06%), and the nodes searched fall by a quarter;
#: on the random polygons of benchmarks/correspond.py by two thirds.
WORK_START_PRUNE = 1.5
#: Contour pairs with at least this many vertex pairs fill their bending tables, and run
#: the start search's two halves, in two threads (below it a thread costs more than it saves)
THREADED_ENTRIES = 20_000
#: Samples per contour for the circle-projection alignment.
MERGE_SAMPLES = 512
#: Points spaced along each drawing's outlines to estimate the alignment (four times as
#: many make the outline they are measured against).
ALIGN_POINTS = 128
#: Step of the search over turns after whitening, in degrees.
ALIGN_STEP_DEGREES = 10.0
#: Turns (the best local minima of the search) refined by ICP.
ALIGN_CANDIDATES = 4
#: ICP rounds per candidate.
ALIGN_ROUNDS = 10
#: Largest RMS distance, over B's diagonal, left between A carried by the alignment and B
#: for the alignment to be used; above it the drawings are different, not moved.
ALIGN_RESIDUAL = 0.015
#: Largest |log| ratio of the two shapes' first affine moment invariants for an alignment
#: to be looked for (an affine image has the same invariant; flattening moves it ~1e-3).
ALIGN_INVARIANT = 0.1
#: An aligned shape whose alignment turns by at least this many degrees is blended as a
#: turn (``alignment="auto"``): matched in A's frame, moved by the interpolated pose.
ALIGN_TURN_DEGREES = 1.0
#: Largest turn (degrees) an alignment may have.
ALIGN_MAX_TURN = 95.0
#: Largest distance, over the shape's diagonal, between a shape and its mirror image for it
#: to count as mirror-symmetric (its correspondence and in-betweens are then kept so).
SYMMETRY_TOLERANCE = 0.003
#: Largest distance, over the shape's diagonal, between a compatible segment's nodes
#: reflected and its mirror-image segment's, for a mesh path's frames to be made symmetric
#: row by row (:mod:`vecblend.morph.mirror`; the drawings' own tolerance, twice: both nodes).
MIRROR_ROW_TOLERANCE = 2 * SYMMETRY_TOLERANCE
#: How near (in turns of a contour's arc length) a node's mirror image must fall to a node
#: to be taken as that node, in a symmetric correspondence
#: (:func:`vecblend.correspondence.symmetry.symmetric_locations`).
MIRROR_SNAP = 1e-4
#: How near (in turns) a place's mirror image must fall to a place of a symmetric
#: correspondence to count as that place (the drawings are symmetric only to
#: ``SYMMETRY_TOLERANCE``): farther, the image is a place the correspondence lacks.
MIRROR_PLACE = 1e-3
#: Flatness tolerance for sampling curves for matching, relative to the contour's size.
SAMPLE_TOLERANCE = 0.01

# --- Pairing ------------------------------------------------------------------------------
#: Weight of |log(area ratio)| against centroid distance (in viewBox-normalised units).
PAIR_SIZE_WEIGHT = 0.1
#: Weight of the OKLab distance between fill colours when pairing shapes.
PAIR_COLOUR_WEIGHT = 0.3
#: Cost of leaving a shape or contour without a partner.
PAIR_UNMATCHED = 0.5

#: Grid (per side) over a shape's box on which the point inside it nearest a leftover
#: contour's carried centroid is looked for, when that centroid falls outside the shape.
LEFTOVER_GRID = 48

# --- Vertex paths -----------------------------------------------------------------------
#: Floor of the closing weights of the intrinsic path, relative to the mean edge length,
#: so that a pure rotation (no length changes) is not singular.
INTRINSIC_WEIGHT_FLOOR = 0.05

# --- warps ------------------------------------------------------------------------------
#: Beier & Neely's field-warp constants: a (smoothness near a line), b (fall-off), p (line
#: length's weight). The paper suggests a small positive a, b in [0.5, 2], p in [0, 1].
FIELD_A = 0.001
FIELD_B = 2.0
FIELD_P = 0.5
#: A warped curve is refined until it is within this fraction of the drawing's diagonal of
#: the true image of the original curve.
WARP_TOLERANCE = 5e-4
#: Most times one segment is halved while refining a warp (2**depth pieces at most).
WARP_MAX_DEPTH = 12

# --- vertex paths on meshes (vecblend.morph.meshpaths) ---
#: flatness of the polygons a mesh is built on, a fraction of the shape's diagonal
MESH_TOLERANCE = 0.002
#: most flattened vertices per shape (the tolerance is coarsened past it)
MESH_MAX_VERTICES = 3000
#: loops a contour makes by crossing itself (where it closes, at a cusp) up to this part of
#: the shape's diagonal across are collapsed before it is meshed
MESH_UNTIE = 0.01
#: sweeps that move an embedded frame towards its straight-line reference (0: the plain
#: convex-combination embedding), and the part of its area a triangle keeps at least in a step
EMBED_ROUNDS = 50
EMBED_KEEP = 0.5
#: an embedded frame trusts its reference's weights at a vertex fully when the flattest
#: triangle around it has doubled area at least this times its longest edge squared, and
#: less, down to the intrinsic stars', as it flattens to nothing (``Embedding.weights``):
#: over 151 times on 30 icon pairs a contour vertex's largest step fell from a median 19 to
#: 10 times the straight blend's with 0.05 (0.2: 8, but a pair stalled; 0.01: 11.5)
EMBED_TRUST = 0.05
#: the time at which an embedded path compares its references (``closest_reference``)
EMBED_CHOICE_T = 0.5
#: how far a meshed frame's curve piece may stray from its mesh edge: this part of the way
#: to the centroid of the mesh triangle beside it (below 1, so that two pieces meet only at
#: their common ends)
MESH_CURVE_ROOM = 0.9
#: times (evenly inside (0, 1)) at which ``auto`` checks the rigid path's frames
RIGID_CHECKS = 15
