"""tanksim-vof: the ``vof`` fluid backend of tanksim.

Incompressible two-phase (liquid + air) Navier-Stokes equations in the moving
tank frame on a staggered (MAC) Cartesian grid, the free surface tracked by a
geometric PLIC volume-of-fluid scheme, loads integrated from the wall stress
(the seed paper's fluid model, Biglarbegian & Zu 2006, section 3, eq. 26-31).

Modules, each with one job, depending on each other in one direction:

``grid``        grid option parsing, spacings and coordinates
``walls``       the solid-wall treatment: box walls, or a prismatic tank's cut cells
``section_clip`` exact areas of a cross-section in cell rectangles and on grid lines
``cutcells``    cut cells: open volume fractions, face apertures, bulkheads, baffles, wall tensors
``merging``     small cut cells merged with a neighbour for the VOF (groups, redistribution, step bound)
``plic``        PLIC geometry: Youngs normals, plane/cube volume and its inverse
``advection``   Weymouth-Yue split geometric VOF advection (eq. 28)
``momentum``    momentum predictor: advection, viscosity, apparent body force (eq. 27)
``multigrid``   multigrid-preconditioned CG for the variable-density Poisson equation
``mgkernels``   numba kernels of the multigrid PCG (per level, and the fused solve in one call)
``pressure``    the projection (eq. 26): variable-density (MG-CG or LU) or Dodd-Ferrante split + DCT
``step_kernels`` one compiled call per phase of a step (predictor, advection + transport, checks)
``loads``       wall-stress integration of F_L, M_L (eq. 29-31) and diagnostics sums
``surface``     the free surface as a triangle mesh (PLIC facets)
``backend``     the :class:`VofBackend` (time stepping, sub-cycling, checks)
``plugin``      the pluggy hook registering the backend
"""

from .backend import VofBackend

__all__ = ["VofBackend"]
