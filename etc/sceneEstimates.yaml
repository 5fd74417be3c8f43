# The suite's own measurements behind sphSolve's start-up report, "What the scene needs"
# (libsph/solver/SceneReport.cpp): each table is copied from the section of
# etc/doc/validation.md it names; where a table is re-measured, update it here too.
compressibility:
  # the 30 degree wedge's C_F by c0 at V = 5 m/s (validation.md, Slamming: "The
  # weak-compressibility artefact, by c0"), relative to c0 = 600 m/s
  mach: [0.0125, 0.02, 0.0333, 0.05]
  errorPercent: [-0.3, -1.4, -3.7, -6.3]
resolution:
  # wedgeEntry's convergence (validation.md, Slamming: "Convergence with the tutorial's
  # scheme"): C_F's error against Zhao & Faltinsen, by the particles per geometric wetted
  # half-width (the body's half-breadth at the still water level, over dx) at the start of
  # the sphSlamLoads window (4 ms), as this report counts them at dx 0.005, 0.0025, 0.00125 m
  particlesPerHalfWidth: [6.96, 13.9, 27.8]
  errorPercent: [6.7, 1.8, 0.3]
