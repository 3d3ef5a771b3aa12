#!/usr/bin/env bash
# The CI recipe of docs/ci.md: evolve a creature, check its replay, and
# render its gait loop, sprite sheet, keyframes, evolution film and fitness
# plot into artifacts/. docs/ci.md's workflow runs these same skelevo
# commands (test/ci-recipe.test.js keeps the two in step), and .ci/run runs
# this script, so the recipe is tested on every CI run.
# Usage: scripts/ci-recipe.sh [WORKDIR]   (SKELEVO: the command, default "npx skelevo")
set -euo pipefail
cd "${1:-.}"
skelevo() { ${SKELEVO:-npx skelevo} "$@"; }

# recipe:begin
skelevo evolve --recipe walk --preset human --seed 1 --out runs/walker --force --quiet
skelevo replay runs/walker/elite.json
skelevo render runs/walker --loop --out artifacts/loop
skelevo render runs/walker --loop --format spritesheet --width 128 --height 128 --out artifacts/spritesheet
skelevo export-animation runs/walker --loop --out artifacts/animation
skelevo render runs/walker --film --out artifacts/film
skelevo plot runs/walker --out artifacts/fitness.png
# recipe:end
