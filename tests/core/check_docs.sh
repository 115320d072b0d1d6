#!/usr/bin/env bash
# ctest docs_stand_alone: the documents stand alone in the repository.
#  - no path to files outside the repository and no absolute home/work/tmp paths in docs/,
#    README.md, examples/ or the sources (safety, sim, firmware, hal, tests)
#    (../shared, /work, /root, /home, ~/, and the notes facts.md, robots.md, danger-zones-paper.txt
#    that live outside it);
#  - every generated block (<!-- generated:NAME begin --> ... end) is closed and has been generated
#    (toolchain/regen-docs.sh NAME writes it; "(not yet generated" marks one that never was).
# Usage: tests/core/check_docs.sh [repository root]
set -euo pipefail
cd "${1:-$(dirname "$0")/../..}"
status=0
if grep -rnE '\.\./shared|/work/|/root/|/home/|~/|/tmp/|(^|[^A-Za-z_])(facts|robots)\.md|danger-zones-paper' \
     docs/*.md README.md examples safety sim firmware hal \
     $(find tests -type f ! -name check_docs.sh); then
  echo "docs_stand_alone: FAILED: the lines above point outside the repository; cite the original source and copy the figure into docs/ (docs/references.md)" >&2
  status=1
fi
# Absolute system paths in the documents (the sources may keep #!/usr/bin/env shebangs).
if grep -nE '(^|[^A-Za-z0-9_.~-])/(usr|etc|opt|var|tmp)/' docs/*.md README.md; then
  echo "docs_stand_alone: FAILED: the lines above carry an absolute path; use a repository-relative one or a named placeholder" >&2
  status=1
fi
for f in docs/*.md; do
  begins=$(grep -c '^<!-- generated:[a-z0-9-]* begin -->$' "$f" || true)
  ends=$(grep -c '^<!-- generated:[a-z0-9-]* end -->$' "$f" || true)
  if [ "$begins" != "$ends" ]; then
    echo "docs_stand_alone: FAILED: $f has $begins generated-block begin markers but $ends end markers" >&2
    status=1
  fi
  if grep -n '^(not yet generated' "$f"; then
    echo "docs_stand_alone: FAILED: $f has a block never generated (run toolchain/regen-docs.sh --list, then toolchain/regen-docs.sh NAME)" >&2
    status=1
  fi
done
[ "$status" = 0 ] && echo "docs_stand_alone: OK"
exit "$status"
