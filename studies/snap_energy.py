"""Snap energy: the energy each Fig 8a strip releases when it snaps at its snap-off point.

The study is ``peelcont.studies.snap_energy`` (also ``peelcont study snap-energy``); this
script runs it: ``python studies/snap_energy.py [--quick] [--out DIR]``, by default into
``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("snap-energy", __file__)
