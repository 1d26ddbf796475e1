"""Symbolic derivation of closed-form equations of motion (the Piogram paper's PIODYM-I, done better).

>>> from app.symbolic import derive
>>> d = derive("pendulum2")
>>> d.joints, len(d.tau), d.M.shape
(2, 2, (2, 2))

See app.symbolic.derive for the method and app.symbolic.params for the
parameters of ``parameters="symbolic"``.
"""

from app.symbolic.derivation import Derivation
from app.symbolic.derive import DerivationCancelled, derive
from app.symbolic.ops import Ops

__all__ = ["Derivation", "DerivationCancelled", "Ops", "derive"]
