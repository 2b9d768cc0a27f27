"""Accuracy against cost: mesh, adhesion quadrature, step length and tolerance of the gecko run.

The study is ``peelcont.studies.accuracy_cost`` (also ``peelcont study accuracy-cost``);
this script runs it: ``python studies/accuracy_cost.py [--quick] [--out DIR]``, by default
into ``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("accuracy-cost", __file__)
