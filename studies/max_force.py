"""Fig 10: maximum peeling force against the bending stiffness EI/EI0, with its limits.

The study is ``peelcont.studies.max_force`` (also ``peelcont study max-force``); this script
runs it: ``python studies/max_force.py [--quick] [--out DIR]``, by default into
``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("max-force", __file__)
