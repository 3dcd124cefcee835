"""Generators of the external NLP corpus: one module per family of sources."""
from dataclasses import dataclass, field
from typing import Callable, Optional, Tuple


@dataclass
class Problem:
    name: str
    build: Callable  # () -> a Pyomo ConcreteModel, ready to write
    source: str  # where the model was published (repository + path + commit, or paper)
    licence: str
    tags: Tuple[str, ...] = ()  # unconstrained, bounds, equality, inequality, degenerate, badly-scaled, large, ocp, estimation, process
    why: str = ""
    optimum: Optional[float] = None  # published optimal objective, where there is one
    io_options: dict = field(default_factory=dict)  # extra options of Pyomo's NL writer
