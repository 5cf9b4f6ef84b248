"""A tiny check collector for the baseline test scripts: every failed check
is printed, and the script exits 1 when any failed."""


class Checks:
    def __init__(self, name):
        self.name = name
        self.failures = []

    def fail(self, message):
        self.failures.append(message)
        print("FAIL:", message)

    def true(self, condition, message):
        if not condition:
            self.fail(message)

    def finish(self):
        if self.failures:
            print("%s: %d check(s) failed" % (self.name, len(self.failures)))
            return 1
        print("%s: all checks passed" % self.name)
        return 0
