description: >-
  system/studyDict: a study of the case for sphStudy. Every variant (a set of dictionary keys
  and values) runs at every spacing in a copy of the case under the study folder; each run's
  wall time, particle-steps per second, peak memory, steps, blow-up and scores are written to
  <folder>/study.csv, and the charts (each score's error against wall time with the Pareto
  front, and against the spacing with the fitted order) to <folder>/<score>.png. With a
  stability block the study is a stability map instead (stability below).
keys:
  folder:
    type: word
    default: study
    doc: the folder of the runs, relative to the case; each run in <folder>/<variant>-dx<dx>/
  spacings:
    type: scalarList
    unit: m
    optional: true
    doc: >-
      the particle spacings every variant runs at (set as sphGenerateDict's dx) (absent - the
      case's own spacing only)
  variants:
    type: list
    required: true
    doc: >-
      the variants; the one named default, or else the first, is marked on the charts as
      the case's default (give it no settings to mean the case as it stands)
    element:
      type: dict
      keys:
        name:
          type: word
          required: true
          doc: the variant's name (letters, digits, '.', '_' and '-'; the run folders are named after it)
        set:
          type: settings
          default: {}
          doc: >-
            the keys this variant changes, each a dictionary file and key path with its value,
            e.g. "sphSchemes.kernel: cubicSpline", "controlDict.CFL: 0.4", "sphSchemes.shifting:
            {type: fickian, coefficient: 1}"; the file is looked for in system/ then constant/,
            and the changed file must pass its own schema
  set:
    type: settings
    default: {}
    doc: >-
      keys every run changes, before its variant's own (e.g. "controlDict.endTime: 0.3" to
      shorten the runs of a stability map); the same form as a variant's set
  stability:
    type: dict
    optional: true
    doc: >-
      a stability map instead of a plain study: every variant at every spacing runs along
      the values of one setting, in the order given (from the mildest to the harshest),
      until a run is unstable: sphSolve stops (a blow-up, a violated limit, a particle out
      of the domain) or, with maxChangePercent, a score moves too far from its value at the
      first; the values beyond the first unstable run are not run. study.csv gets each
      run's ladder (its variant and spacing), the setting's value and a stable column, and
      <folder>/stability.png draws the stable range of each ladder
    keys:
      parameter:
        type: word
        required: true
        doc: >-
          the setting changed, a dictionary file and key path as in a variant's set, e.g.
          controlDict.CFL (raised), fluidProperties.c0 (lowered) or sphGenerateDict.dx
          (coarsened; then no spacings)
      values:
        type: scalarList
        required: true
        doc: the values tried, in order; a run at each until the first unstable one
      maxChangePercent:
        type: scalar
        range: "(0, inf)"
        optional: true
        doc: >-
          a finished run whose score differs by more than this many percent from the same
          variant's (and spacing's) run at the first value is unstable too: the noise of a
          step too long shows in the loads before it blows up (absent - only a run that
          sphSolve stops)
  scores:
    type: list
    optional: true
    doc: >-
      the quantities scored in each run, each against its reference value (at least one;
      a stability map may have none)
    element:
      type: select
      types:
        slamLoads:
          doc: >-
            a figure of sphSlamLoads' summary (postProcessing/sphSlamLoads/<body>/summary.csv)
            against one of its references; sphSlamLoads is run after sphSolve (its plots off)
          keys:
            name:
              type: word
              required: true
              doc: the score's name in the CSV and the chart's file name
            quantity:
              type: word
              required: true
              doc: the summary's quantity, e.g. "C_F (window mean)"
            reference:
              type: word
              required: true
              doc: the summary's reference, e.g. "Zhao & Faltinsen 1993"
            referenceValue:
              type: scalar
              optional: true
              doc: the reference value (absent - the summary's own)
        table:
          doc: >-
            a value in a CSV table a run writes (a function object's, or one its postProcess
            commands write), against a reference value
          keys:
            name:
              type: word
              required: true
              doc: the score's name in the CSV and the chart's file name
            file:
              type: word
              required: true
              doc: the table, relative to the run's case folder, e.g. surgeFront.csv
            column:
              type: word
              required: true
              doc: the column's name in the table's header
            at:
              type: scalar
              optional: true
              doc: >-
                the value of the first column at which the column is read, interpolated
                linearly (absent - the last row)
            referenceValue:
              type: scalar
              required: true
              doc: the reference value
  peers:
    type: list
    default: []
    doc: >-
      results of other codes on the same case, not run but drawn on the charts as labelled
      points (black diamonds, outside the Pareto front) and written to study.csv with status
      peer: what a user compares the suite's runs with
    element:
      type: dict
      keys:
        name:
          type: word
          required: true
          doc: the peer's label, e.g. "PySPH 1.0b1 dam_break_2d"
        source:
          type: word
          required: true
          doc: where and how its figures were measured (the machine, threads, the command)
        dx:
          type: scalar
          unit: m
          range: "(0, inf)"
          optional: true
          doc: its particle spacing (absent - not given)
        wallTime:
          type: scalar
          unit: s
          range: "(0, inf)"
          required: true
          doc: its wall time for the case
        scores:
          type: list
          required: true
          doc: its values of the study's scores (each named as in scores), against the same references
          element:
            type: dict
            keys:
              name: {type: word, required: true, doc: the score's name}
              value: {type: scalar, required: true, doc: the peer's value}
  postProcess:
    type: wordList
    default: []
    doc: >-
      shell commands run in each run's case folder after sphSolve (and sphSlamLoads), e.g.
      "/usr/bin/python3 surgeFront.py . --no-plot"; a failing one fails the run
  threads:
    type: integer
    range: "[0, inf)"
    default: 0
    doc: OpenMP threads of each run (0 - all; the runs are made one at a time)
  keepStates:
    type: bool
    default: true
    doc: >-
      keep each run's particle states; false - a finished run's time folders (0/ included)
      and .pvd series are removed once it is scored, its dictionaries, logs, postProcessing/
      and record kept (a study of the wedge at dx 0.0025 m holds some 0.8 GB of states); a
      run that sphSolve stopped keeps its states, to be looked at
  plots:
    type: bool
    default: true
    doc: draw the charts (with Debian's /usr/bin/python3 and matplotlib)
