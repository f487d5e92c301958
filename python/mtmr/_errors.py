"""The exception of the mtmr package."""


class ScenarioError(ValueError):
    """Bad input: a scenario (or simulation) file or text that does not load.

    ``str(error)`` is the message the command line prints,
    ``FILE:LINE:COL: message`` (or ``FILE: message`` where no location
    exists).  The parts are also attributes:

    Attributes:
        message: the bare message, without the location.
        file: the file name ("<string>" for text, "<dict>" for a dict).
        line: 1-based line, 0 when unknown.
        column: 1-based column, 0 when unknown.
    """

    def __init__(self, text, message="", file="", line=0, column=0):
        super().__init__(text)
        self.message = message or text
        self.file = file
        self.line = line
        self.column = column

    def __reduce__(self):
        return (type(self), (str(self), self.message, self.file, self.line, self.column))
