"""Pure-bending peel: the end moment's plateau against the analytic moment of theory §6.

The study is ``peelcont.studies.pure_bending`` (also ``peelcont study pure-bending``); this
script runs it: ``python studies/pure_bending.py [--quick] [--out DIR]``, by default into
``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("pure-bending", __file__)
