"""The exceptions nmpcc raises (the native module raises these classes)."""

import json


class NmpccError(Exception):
    """A command that ran and failed: a scenario that does not exist, a
    solver option it does not take, a plant that left its model's domain.
    The message names the model's file, line and column where it points
    into the model."""


class ModelError(NmpccError):
    """A model (or a scenario override) with errors. ``diagnostics`` lists
    every error and warning as dicts (severity, message, file, line, column,
    hints); ``file``, ``line`` and ``column`` are the first error's."""

    def __init__(self, rendered, diagnostics_json):
        self.diagnostics = json.loads(diagnostics_json)
        errors = [d for d in self.diagnostics if d["severity"] == "error"]
        first = errors[0] if errors else (self.diagnostics[0] if self.diagnostics else {})
        self.file = first.get("file")
        self.line = first.get("line")
        self.column = first.get("column")
        self.message = first.get("message")
        super().__init__(rendered)
