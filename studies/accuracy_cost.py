"""Accuracy against cost across stiffness: mesh, quadrature, step caps, tolerance and cutoff.

The study is ``peelcont.studies.accuracy_cost`` (also ``peelcont study accuracy-cost``);
this script runs it: ``python studies/accuracy_cost.py [--quick] [--out DIR]``, by default
into ``studies/output``. The full study traces the gecko strip at E/E0 = 1/30, 1, 100
and 1e6 (several minutes); ``--quick`` only E/E0 = 100 (seconds).
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("accuracy-cost", __file__)
