"""Fig 8b: P(u) for A_H/A_H0 = 10, 3.33, 1, 0.333, 0.1 at E = E0, and the scaling identity.

The study is ``peelcont.studies.adhesion_curves`` (also ``peelcont study adhesion-curves``);
this script runs it: ``python studies/adhesion_curves.py [--quick] [--out DIR]``, by default
into ``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("adhesion-curves", __file__)
