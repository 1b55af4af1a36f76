# Integration tests run the binaries on small cases (label: integration).
