"""The app tests' tally: every check counts, the failed ones are listed, and the last line is the
summary a test runner shows."""
import sys


class Checks:
    def __init__(self):
        self.count = 0
        self.failures = []

    def __call__(self, condition, message):
        self.count += 1
        if not condition:
            self.failures.append(message)

    def finish(self):
        for failure in self.failures:
            print("FAIL:", failure, file=sys.stderr)
        print(f"{self.count - len(self.failures)} passed, {len(self.failures)} failed")
        sys.exit(1 if self.failures else 0)
