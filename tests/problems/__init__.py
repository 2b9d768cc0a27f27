"""Small problems with exact solutions, implementing the continuation problem protocol.

Each module defines one problem class and its exact answers: the equilibrium path in
closed form (``path_error``), and the special points along it (``expected``), so that the
engine's tests are parametrized over exact solutions (STYLE 12).
"""
