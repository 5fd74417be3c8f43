"""ParaView snapshot of the cylinder entering at 5 m/s; frames its bottom (y = 1.6 - V t): water coloured by pressure (0 to 120 kPa, Cp 0 to 9.6), the
cylinder in grey, mirrored about the symmetry plane (etc/postProcessing/pvSnapshot.py).

Usage (headless, in the case folder):  xvfb-run -a pvbatch snapshot.py [case] [time]
Writes snapshot.png (the latest time unless a time is given).
"""
import os
import sys

sys.path.insert(0, os.path.join(os.environ["SPH_ETC"], "postProcessing"))
from pvSnapshot import snapshot  # noqa: E402

snapshot("cylinder", lambda t: (0, 1.6 - 5.0 * t + 0.1), scale=0.3, pressure_max=1.2e5)
