description: >-
  constant/bodies: the motion of the rigid bodies sphGenerate built (sphGenerateDict bodies).
  A body not listed here is held fixed. Optional file: without it every body is fixed.
keys:
  bodies:
    type: list
    default: []
    doc: one entry per moving body
    element:
      type: dict
      keys:
        name:
          type: word
          required: true
          doc: the body's particle set (its name in sphGenerateDict)
        motion:
          type: select
          required: true
          doc: the prescribed motion
          types:
            fixed:
              doc: at rest
              keys: {}
            constantVelocity:
              doc: translation at a constant velocity from the start time on
              keys:
                velocity: {type: vector, unit: m/s, required: true, doc: the body's velocity}
