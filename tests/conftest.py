"""Suite-wide test settings.

Hypothesis explores new random examples on every developer run. Under CI (the ``CI`` variable is
set, as ``.ci/run`` runs) it is derandomized, so a red CI can be rerun and reproduced and a green
one stays green for the same commit; the deadline is off everywhere because the 2-core machines
are shared and a slow example is not a failure.
"""

import os

from hypothesis import settings

settings.register_profile("dev", deadline=None)
settings.register_profile("ci", deadline=None, derandomize=True, print_blob=True)
settings.load_profile("ci" if os.environ.get("CI") else "dev")
