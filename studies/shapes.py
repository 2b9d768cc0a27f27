"""Fig 7: the deformed E0 strip at u = 0, at the force peak, at 50 and 100 nm and at snap-off.

The study is ``peelcont.studies.shapes`` (also ``peelcont study shapes``); this script runs
it: ``python studies/shapes.py [--quick] [--out DIR]``, by default into ``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("shapes", __file__)
