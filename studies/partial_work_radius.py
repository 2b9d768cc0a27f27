"""Fig 4: partial works of adhesion w_T, w_M (S9) versus the peeling radius R0, for five h.

The study is ``peelcont.studies.partial_work_radius`` (also ``peelcont study
partial-work-radius``); this script runs it: ``python studies/partial_work_radius.py
[--quick] [--out DIR]``, by default into ``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("partial-work-radius", __file__)
