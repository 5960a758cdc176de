"""The symbolic derivations and generated functions every pendulum solver starts from, built at once.

Each is a deterministic function of the package's source (the Lagrange equations, the averaged
Lagrangian of the model's own Ritz variant, the generated right-hand sides and the compiled flow
module), is
derived with sympy on first use and kept for the life of the process (``functools.lru_cache``).
The book build calls :func:`prepare` in the process its kernels are forked from
(``tools/kernel_zygote.py``), so each derivation is done once per build instead of once per page;
no model's numbers enter any of them.
"""
from __future__ import annotations

from . import _flow, flow, harmonic_balance, symbolic

__all__: list[str] = []

#: the (gravity_sign, quartic_gravity) variants of the averaged Lagrangian built here: the model's
#: own, which every pendulum computation uses (the other three serve one comparison only and are
#: derived where it asks for them)
VARIANTS = ((1, True),)


def prepare() -> None:
    symbolic.lagrange_equations()
    for gravity_sign, quartic in VARIANTS:
        symbolic._coefficient_functions(gravity_sign, quartic)
    flow.rhs_functions()
    flow._combined_function()
    harmonic_balance._pointwise()
    _flow.kernels()
