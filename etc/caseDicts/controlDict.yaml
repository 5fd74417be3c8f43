description: >-
  system/controlDict: run control of sphSolve.
keys:
  application:
    type: word
    default: sphSolve
    doc: the solver this case is run with
  startFrom:
    type: word
    choices: [startTime, latestTime]
    default: latestTime
    doc: start from startTime or from the latest time folder
  startTime:
    type: scalar
    unit: s
    default: 0
    doc: time folder to start from when startFrom is startTime
  endTime:
    type: scalar
    unit: s
    range: "(0, inf)"
    required: true
    doc: simulated time at which the run stops
  writeInterval:
    type: scalar
    unit: s
    range: "(0, inf)"
    required: true
    doc: simulated time between written time folders
  timePrecision:
    type: integer
    range: "[1, 17]"
    default: 6
    doc: significant digits of time folder names
  CFL:
    type: scalar
    range: "(0, 2]"
    default: 0.6
    doc: "acoustic Courant number: dt <= CFL h / (c0 + |v|max). Checked at 0.25-0.6: the dam-break front is unchanged to 0.02% and the still tank to 0.01%; lower it if a violent impact blows up. Where each integrator stops being stable: the stability maps of etc/doc/performance.md (sphStudy)"
  fixedDeltaT:
    type: scalar
    unit: s
    range: "(0, inf)"
    optional: true
    doc: >-
      a constant time step instead of the stability conditions (for comparisons with fixed-step
      codes; steps still end on write times); the solver warns when it exceeds the stable step
      at the start. Absent - the variable step
  maxDeltaT:
    type: scalar
    unit: s
    range: "(0, inf)"
    optional: true
    doc: largest time step (absent - no limit beyond the stability conditions)
  nThreads:
    type: integer
    range: "[0, 1024]"
    default: 0
    doc: OpenMP threads (0 - OMP_NUM_THREADS or all cores)
  logInterval:
    type: integer
    range: "[1, inf)"
    default: 200
    doc: steps between log lines
  domain:
    type: dict
    optional: true
    doc: >-
      the box particles must stay in (what happens to one that leaves it: leavingDomain);
      absent - the bounding box of the initial particles (and of their mirror image where a
      symmetry plane halves the case) grown by a quarter of its size on every side
    keys:
      min: {type: vector, unit: m, required: true, doc: lower corner}
      max: {type: vector, unit: m, required: true, doc: upper corner}
  leavingDomain:
    type: word
    choices: [stop, remove]
    default: stop
    doc: >-
      a fluid particle that leaves the domain (a jet over an open top wall and away): stop -
      the run stops as a blow-up, naming the particle; remove - the particle is removed and
      the run goes on (as DualSPHysics's excluded particles), the count and mass removed
      logged at each removal and at the end, and kept in the fluid's time folders
      (removedParticles, removedMass, removedMomentum: what they carried away) so that a restart goes on counting. A non-finite
      state, or a density or speed outside the limits, still stops the run. Not with the
      arkode or predictorCorrector integrators
  limits:
    type: dict
    doc: bounds whose violation stops the run as a blow-up
    keys:
      densityRatio: {type: scalar, range: "(1, inf)", default: 1.5, doc: "rho / rho0 must stay within [1 / densityRatio, densityRatio]"}
      speed: {type: scalar, unit: m/s, range: "(0, inf)", optional: true, doc: "largest particle speed (absent - c0)"}
  functions:
    type: list
    default: []
    doc: function objects run with the solver, each writing to postProcessing/<name>/<startTime>/
    element:
      type: select
      doc: a function object, chosen by its type
      types:
        probes:
          doc: "fluid fields at fixed points (Shepard-normalised kernel interpolation), to <name>.dat; nan where dry"
          keys:
            name: {type: word, default: probes, doc: name of the output folder and file}
            fields: {type: wordList, default: [pressure], doc: "fluid fields to sample (pressure, density, velocity, ...)"}
            points: {type: vectorList, unit: m, required: true, doc: "the points [[x, y], ...]"}
            writeInterval: {type: scalar, unit: s, range: "(0, inf)", optional: true, doc: "simulated time between samples (absent - every step)"}
        forces:
          doc: "force and moment of the fluid on walls and bodies, pressure and viscous parts, to <name>.dat (N/m in 2D)"
          keys:
            name: {type: word, default: forces, doc: name of the output folder and file}
            sets: {type: wordList, default: [], doc: "wall and body sets ([] - all of them)"}
            writeInterval: {type: scalar, unit: s, range: "(0, inf)", optional: true, doc: "simulated time between samples (absent - every step)"}
        hullPressure:
          doc: >-
            3D: the pressure on a body's surface given as a triangle mesh (STL or PLY, placed as the
            body was generated), at each face's centroid, moving with the body, to <name>.dat (the
            wetted area and the pressure force -sum p n A, in all and per patch) and as a series of
            the surface (surface/*.vtp, <name>.pvd: p, Cp and wet per face) for ParaView; faces on the
            removed side of a symmetry plane are left out
          keys:
            name: {type: word, default: hullPressure, doc: name of the output folder and file}
            body: {type: word, required: true, doc: the body (or wall) set the surface belongs to}
            surface:
              type: dict
              required: true
              doc: the surface mesh, as the stl shape of sphGenerateDict reads it
              keys:
                file: {type: word, required: true, doc: "the mesh file, relative to the case (e.g. constant/geometry/hull.stl)"}
                scale: {type: scalar, default: 1, doc: "factor on the file's coordinates; negative mirrors"}
                rotate: {type: vector, unit: deg, default: [0, 0, 0], doc: "turns about x, then y, then z through the origin, after scaling"}
                translate: {type: vector, unit: m, default: [0, 0, 0], doc: "shift after scaling and turning"}
            patches:
              type: list
              default: []
              doc: named groups of faces, those whose centroid lies in a box (at zero displacement), with their own wetted area and force
              element:
                type: dict
                keys:
                  name: {type: word, required: true, doc: the patch's name in the table}
                  min: {type: vector, unit: m, required: true, doc: lower corner of the box}
                  max: {type: vector, unit: m, required: true, doc: upper corner of the box}
            wetThreshold: {type: scalar, range: "(0, 1)", default: 0.15, doc: "a face is wetted where the fluid's kernel sum at its centroid is at least this; a dry face reads p = 0"}
            referenceSpeed: {type: scalar, unit: m/s, range: "(0, inf)", optional: true, doc: "V of Cp = p / (0.5 rho0 V^2) on the surface files (absent - no Cp)"}
            writeInterval: {type: scalar, unit: s, range: "(0, inf)", optional: true, doc: "simulated time between the table's samples (absent - every step)"}
            surfaceWriteInterval: {type: scalar, unit: s, range: "(0, inf)", optional: true, doc: "simulated time between the surface files (absent - controlDict's writeInterval)"}
        surfacePressure:
          doc: >-
            pressure at sensors on the surface of a body (or wall) that move with it, extrapolated
            from the fluid as the wall boundary does, with each sensor's wetted state, to <name>.dat
          keys:
            name: {type: word, default: surfacePressure, doc: name of the output folder and file}
            body: {type: word, required: true, doc: the body (or wall) set the sensors sit on}
            points: {type: vectorList, unit: m, default: [], doc: "sensor points [[x, y], ...] on the surface, where they are in sphGenerateDict (at zero displacement)"}
            lines:
              type: list
              default: []
              doc: sensors spread evenly along straight faces (2D; in 3D along lines)
              element:
                type: dict
                keys:
                  from: {type: vector, unit: m, required: true, doc: first sensor (at zero displacement)}
                  to: {type: vector, unit: m, required: true, doc: last sensor}
                  n: {type: integer, range: "[2, 1000000]", required: true, doc: number of sensors from 'from' to 'to'}
            arcs:
              type: list
              default: []
              doc: sensors spread evenly along circular arcs (2D), angles counterclockwise from +x
              element:
                type: dict
                keys:
                  centre: {type: vector, unit: m, required: true, doc: centre of the circle (at zero displacement)}
                  radius: {type: scalar, unit: m, range: "(0, inf)", required: true, doc: radius}
                  from: {type: scalar, unit: deg, required: true, doc: angle of the first sensor}
                  to: {type: scalar, unit: deg, required: true, doc: angle of the last sensor}
                  n: {type: integer, range: "[2, 1000000]", required: true, doc: number of sensors}
            wetThreshold:
              type: scalar
              range: "(0, 1)"
              default: 0.15
              doc: >-
                a sensor is wetted where the fluid's kernel sum at it, sum_f V_f W, is at least this
                (about 0.5 under a flat wetted surface); a dry sensor reads p = 0
            writeInterval: {type: scalar, unit: s, range: "(0, inf)", optional: true, doc: "simulated time between samples (absent - every step)"}
