"""Fig 9: shapes of the stiff/weak (E/A_H = 10 E0/A_H0) and soft/strong (A_H/E = 10 A_H0/E0) strip.

The study is ``peelcont.studies.soft_stiff_shapes`` (also ``peelcont study
soft-stiff-shapes``); this script runs it: ``python studies/soft_stiff_shapes.py [--quick]
[--out DIR]``, by default into ``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("soft-stiff-shapes", __file__)
