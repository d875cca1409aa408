# Golden comparisons and command-line tests (see tests/README.md).
