"""Fig 5: partial works of adhesion w_T, w_M (S9) versus the thickness h, for six R0.

The study is ``peelcont.studies.partial_work_height`` (also ``peelcont study
partial-work-height``); this script runs it: ``python studies/partial_work_height.py
[--quick] [--out DIR]``, by default into ``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("partial-work-height", __file__)
