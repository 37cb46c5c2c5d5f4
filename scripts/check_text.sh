#!/usr/bin/env bash
# The project's text speaks of the project alone: this lists every phrase of development history in
# README.md, docs/, experiments/ and the committed report (issue numbers, commit hashes, A/B rounds,
# work-period narratives, dates of past work). Exit status 1 when it finds any.
set -uo pipefail
cd "$(dirname "$0")/.."
files=(README.md docs/*.md experiments/README.md results/report/report.md)
pattern='[Ii]ssue #?[0-9]+|#[0-9]{2,}\b|\bA/B\b|this change|tried and dropped|[Ss]ession|work period|\b(first|second|third|fourth|fifth|sixth|seventh|eighth|ninth|tenth) (pass|work period|stop|attempt|session)|\bv[0-9] (records?|run)s?, 20|moved from the README|\(until 20[0-9]{2}|\b20[0-9]{2}-[0-9]{2}-[0-9]{2}\b|\b(commit|hash) [0-9a-f]{7,12}\b|\b[0-9a-f]{7}[0-9a-f]*\.\.[0-9a-f]{7}'
found=$(grep -nE "$pattern" "${files[@]}" 2>/dev/null || true)
if [ -n "$found" ]; then
  echo "development history in the project's text:" >&2
  echo "$found" >&2
  exit 1
fi
echo "check_text: no development history found in ${#files[@]} files"
