"""Table 1: peeling work up to the snap-off point for each E/E0 of Fig 8a, both ways.

The study is ``peelcont.studies.peeling_work`` (also ``peelcont study peeling-work``); this
script runs it: ``python studies/peeling_work.py [--quick] [--out DIR]``, by default into
``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("peeling-work", __file__)
