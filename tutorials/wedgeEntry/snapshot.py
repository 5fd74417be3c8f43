"""ParaView snapshot of the 30 degree wedge entering at 5 m/s; frames its keel (y = 1.6 - V t) and spray roots: water coloured by pressure (0 to 120 kPa, Cp 0 to 9.6), the
wedge in grey, mirrored about the symmetry plane (etc/postProcessing/pvSnapshot.py).

Usage (headless, in the case folder):  xvfb-run -a pvbatch snapshot.py [case] [time]
Writes snapshot.png (the latest time unless a time is given).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ["SPH_ETC"], "postProcessing"))
from pvSnapshot import snapshot  # noqa: E402

snapshot("wedge", lambda t: (0, 1.6 - 5.0 * t + 0.08), scale=0.2, pressure_max=1.2e5)
