"""Fig 2: Kendall's peeling force F(α) for w = w∞/2, w∞, 2w∞, normalised by EA and by F_ref.

The study is ``peelcont.studies.kendall`` (also ``peelcont study kendall``); this script
runs it: ``python studies/kendall.py [--quick] [--out DIR]``, by default into
``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("kendall", __file__)
