"""Fig 8a: peeling force P(u) of the gecko strip for E/E0 = 0.1, 0.3, 1, 3, 10, 100, 1e3, 1e4.

The study is ``peelcont.studies.stiffness_curves`` (also ``peelcont study
stiffness-curves``); this script runs it: ``python studies/stiffness_curves.py [--quick]
[--out DIR]``, by default into ``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("stiffness-curves", __file__)
