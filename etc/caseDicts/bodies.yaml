description: >-
  constant/bodies: the motion of the rigid bodies sphGenerate built (sphGenerateDict bodies).
  A body not listed here is held fixed. Optional file: without it every body is fixed.
keys:
  bodies:
    type: list
    default: []
    doc: one entry per moving body (translation; the body keeps its orientation)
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
                rotation: {ref: rotation, optional: true, doc: "turning about the body's referencePoint (2D; absent - none)"}
            surfaceVelocity:
              doc: >-
                the body stays in place while its surface moves at this velocity along itself
                (a lid or a belt): its particles carry the velocity for the wall boundary's
                no-slip condition, their positions do not change
              keys:
                velocity: {type: vector, unit: m/s, required: true, doc: the surface's velocity (tangential to it)}
                slidingPart:
                  type: dict
                  optional: true
                  doc: >-
                    the box holding the particles that slide; the others are at rest (a lid
                    that reaches over the side walls slides only between them). Absent - all
                  keys:
                    min: {type: vector, unit: m, required: true, doc: lower corner}
                    max: {type: vector, unit: m, required: true, doc: upper corner}
            velocityTable:
              doc: >-
                translation with the velocity interpolated linearly between rows; before the
                first time the first velocity, after the last time the last
              keys:
                times: {type: scalarList, unit: s, required: true, doc: "increasing times [t0, t1, ...]"}
                velocities: {type: vectorList, unit: m/s, required: true, doc: "the velocity at each time [[vx, vy], ...]"}
                rotation: {ref: rotation, optional: true, doc: "turning about the body's referencePoint (2D; absent - none)"}
            sinusoidal:
              doc: >-
                oscillation from where the body was generated: displacement
                A (sin(2 pi f t + phase) - sin(phase)), t the simulated time
              keys:
                amplitude: {type: vector, unit: m, required: true, doc: the amplitude A (a vector)}
                frequency: {type: scalar, unit: Hz, range: "(0, inf)", required: true, doc: the frequency f}
                phase: {type: scalar, unit: deg, default: 0, doc: the phase at t = 0}
                rotation: {ref: rotation, optional: true, doc: "turning about the body's referencePoint (2D; absent - none)"}
definitions:
  rotation:
    type: select
    doc: turning of a body about its reference point, counterclockwise
    types:
      constantRate:
        doc: a constant rate of turn from the start time on
        keys:
          rate: {type: scalar, unit: deg/s, required: true, doc: the rate of turn}
      sinusoidal:
        doc: "angle A (sin(2 pi f t + phase) - sin(phase)) from where the body was generated"
        keys:
          amplitude: {type: scalar, unit: deg, required: true, doc: the amplitude A}
          frequency: {type: scalar, unit: Hz, range: "(0, inf)", required: true, doc: the frequency f}
          phase: {type: scalar, unit: deg, default: 0, doc: the phase at t = 0}
