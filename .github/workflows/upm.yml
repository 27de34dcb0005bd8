# Publishes the package files only (what `npm pack` puts in the tarball, driven by package.json "files") to the
# `upm` branch, so users can install with https://github.com/<org>/<repo>.git#upm. A release tag v<version>
# also gets a matching tag upm/v<version> on that branch.
name: UPM branch

on:
  push:
    branches: [main]
    tags: ['v*']
  workflow_dispatch:

permissions:
  contents: write

concurrency:
  group: upm-branch
  cancel-in-progress: false

jobs:
  publish:
    runs-on: ubuntu-latest
    steps:
      - uses: actions/checkout@v4
        with:
          fetch-depth: 0

      - uses: actions/setup-node@v4
        with:
          node-version: 20

      - name: Pack the package files
        run: |
          set -euo pipefail
          tarball="$(npm pack --silent)"
          mkdir -p "$RUNNER_TEMP/pkg"
          tar -xzf "$tarball" -C "$RUNNER_TEMP/pkg"
          rm "$tarball"
          echo "Packed files:"
          (cd "$RUNNER_TEMP/pkg/package" && find . -type f | sort)

      - name: Commit them to the upm branch
        run: |
          set -euo pipefail
          git config user.name "github-actions[bot]"
          git config user.email "41898282+github-actions[bot]@users.noreply.github.com"
          version="$(node -p "require('./package.json').version")"
          if git ls-remote --exit-code --heads origin upm >/dev/null; then
            git fetch origin upm
            git worktree add "$RUNNER_TEMP/upm" origin/upm
            git -C "$RUNNER_TEMP/upm" checkout -B upm
          else
            git worktree add --detach "$RUNNER_TEMP/upm"
            git -C "$RUNNER_TEMP/upm" checkout --orphan upm
          fi
          cd "$RUNNER_TEMP/upm"
          git rm -rq --ignore-unmatch .
          git clean -fdxq
          cp -a "$RUNNER_TEMP/pkg/package/." .
          git add -A
          if git diff --cached --quiet; then
            echo "upm branch already up to date"
          else
            git commit -q -m "Package ${version} from ${GITHUB_SHA}"
            git push origin upm
          fi
          if [[ "${GITHUB_REF}" == refs/tags/v* ]]; then
            tag="upm/${GITHUB_REF#refs/tags/}"
            git tag -f "$tag"
            git push -f origin "$tag"
          fi
