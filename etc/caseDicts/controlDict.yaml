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
