"""The exception the engine raises for bad input (C++ common::InputError)."""


class InputError(ValueError):
    """Bad input: a scenario, sweep, vehicle, route, trace or .tir file, or a value set from
    Python, that the engine refuses.

    str(err) is the engine's message, "FILE:LINE: key 'KEY': what was expected"; the parts are
    attributes:
      file    the file (or "<text>", "<dict>", the scenario's source) the error is in
      line    its line, from 1; 0 when there is none (a value set from Python)
      key     the scenario key, e.g. "rig.load_n"; "" when the error is about no key
      detail  what was expected
    """

    def __init__(self, message, file="", line=0, key="", detail=""):
        super().__init__(message)
        self.file = file
        self.line = line
        self.key = key
        self.detail = detail
