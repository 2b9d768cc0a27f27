"""Rigid limits: P∞,1 and the hinged strip's P∞,2(α) (S8) with its maximum; P∞,free (S8b).

The study is ``peelcont.studies.rigid_limits`` (also ``peelcont study rigid-limits``); this
script runs it: ``python studies/rigid_limits.py [--quick] [--out DIR]``, by default into
``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("rigid-limits", __file__)
