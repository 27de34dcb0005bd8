# Builds the package's .NET side (Core, stand-ins, tests) and runs the whole test suite, as .ci/run does.
name: .NET tests

on:
  push:
    branches: [main]
  pull_request:
  workflow_dispatch:

jobs:
  test:
    runs-on: ubuntu-latest
    timeout-minutes: 60
    steps:
      - uses: actions/checkout@v4

      - uses: actions/setup-dotnet@v4
        with:
          dotnet-version: 10.0.x

      - name: Restore, build and test
        run: bash .ci/run

      - name: Upload test results
        if: always()
        uses: actions/upload-artifact@v4
        with:
          name: dotnet-test-results
          path: DotNet~/TestResults
          if-no-files-found: ignore
