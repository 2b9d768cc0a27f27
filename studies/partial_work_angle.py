"""Fig 6: partial works of adhesion w_T, w_M (S9) versus the final peeling angle α_d.

The study is ``peelcont.studies.partial_work_angle`` (also ``peelcont study
partial-work-angle``); this script runs it: ``python studies/partial_work_angle.py [--quick]
[--out DIR]``, by default into ``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("partial-work-angle", __file__)
