"""Force-controlled peel of a soft strip at several angles against Kendall (beyond the paper).

The study is ``peelcont.studies.kendall_angle`` (also ``peelcont study kendall-angle``);
this script runs it: ``python studies/kendall_angle.py [--quick] [--out DIR]``, by default
into ``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("kendall-angle", __file__)
