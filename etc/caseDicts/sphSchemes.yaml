description: >-
  system/sphSchemes: the numerical method. The kernel and h also fix how many wall and body
  particle layers sphGenerate builds (enough to fill the kernel support).
keys:
  kernel:
    type: word
    choices: [cubicSpline, wendlandC2, quinticSpline]
    default: cubicSpline
    doc: smoothing kernel (support radius 2h, 2h, 3h)
  hdx:
    type: scalar
    range: "[0.5, 4]"
    default: 1.3
    doc: smoothing length h in units of the particle spacing dx
