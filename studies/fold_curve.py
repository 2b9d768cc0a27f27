"""The continuous Table 1: the snap-off fold and its peeling work as functions of E, and the cusp.

The study is ``peelcont.studies.fold_curve`` (also ``peelcont study fold-curve``); this
script runs it: ``python studies/fold_curve.py [--quick] [--out DIR]``, by default into
``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("fold-curve", __file__)
