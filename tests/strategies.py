"""Hypothesis strategies for admissible physical parameters (shared by the physics tests)."""

from __future__ import annotations

from hypothesis import strategies as st

from nflag.model.rft import DragCoefficients, flagellum_constants, helix

# Helices spanning slender E. coli-like filaments to short fat ones; every draw is a
# physically admissible (negative-definite) flagellum because it comes from RFT.
helices = st.builds(
    lambda L, pitch, radius, hand, c, gamma: flagellum_constants(
        helix(L, pitch, radius, hand), DragCoefficients.from_prefactor(c, gamma), per_panel=24
    ),
    L=st.floats(0.5, 20.0),
    pitch=st.floats(0.5, 4.0),
    radius=st.floats(0.02, 0.5),
    hand=st.sampled_from([-1, 1]),
    c=st.floats(0.05, 0.5),
    gamma=st.floats(0.4, 0.95),
)
kappas = st.floats(0.05, 50.0)
