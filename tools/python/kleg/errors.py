"""The errors kleg raises."""


class InputError(ValueError):
    """Bad input: a scenario, an override, a file it names.

    ``str(error)`` is the command line's one line, ``file:line: key: message``
    (``kleg`` prints it after ``kleg: ``); ``file``, ``line`` (1-based, 0 when
    unknown) and ``key`` (dotted) say where.
    """

    def __init__(self, message: str, file: str = "", line: int = 0, key: str = "") -> None:
        super().__init__(message)
        self.file = file
        self.line = line
        self.key = key

    def __reduce__(self):  # crosses process boundaries whole (sweeps)
        return (type(self), (str(self), self.file, self.line, self.key))


class OutputError(OSError):
    """Outputs cannot go where they were asked to; the message names the path."""
