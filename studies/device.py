"""Loading device: the snap-off point and peeling work under a spring of stiffness k, rigid to soft.

The study is ``peelcont.studies.device`` (also ``peelcont study device``); this script
runs it: ``python studies/device.py [--quick] [--out DIR]``, by default into
``studies/output``.
"""

from peelcont.studies import script_main

if __name__ == "__main__":
    script_main("device", __file__)
