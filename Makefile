# tgg — Temporal Grounding Graphs.  `make demo` and `make test` work on a fresh clone.
PY      ?= python3
VENV    := .venv
BIN     := $(VENV)/bin
STAMP   := $(VENV)/.installed
export MUJOCO_GL ?= egl
export PYTHONHASHSEED := 0

.PHONY: setup test test-fast demo lint bench corpus clean docs

setup: $(STAMP)

$(STAMP): pyproject.toml
	@test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e '.[dev,cluster]'
	@touch $(STAMP)

test: setup
	$(BIN)/python -m pytest

# the suite without the tests marked slow (each over ~2 s: corpus builds, pools, video)
test-fast: setup
	$(BIN)/python -m pytest -m "not slow"

lint: setup
	$(BIN)/ruff check .
	$(BIN)/ruff format --check .

# The paper's example (c): "The box and the can are my snack." "Pack up my snack."
demo: setup
	$(BIN)/tgg corpus build --spec corpus/examples/c_box_and_can_snack.yaml -o demo_out/corpus
	COLUMNS=$${COLUMNS:-120} $(BIN)/tgg ground demo_out/corpus/episodes/example-c.mcap --plans demo_out/plans \
		--simulate --rrd demo.rrd
	@echo
	@echo "Wrote demo.rrd. Open it in Rerun with:  $(BIN)/rerun demo.rrd"

bench: setup
	@for b in benchmarks/*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

corpus: setup
	$(BIN)/tgg corpus build

clean:
	rm -rf $(VENV) build *.egg-info .pytest_cache .ruff_cache

# docs/cli.md from the commands' own --help
CLI_PAGES := "" ingest info detect parse ground simulate "corpus build" "corpus check" \
	"eval corpus" "train detector" "train tracker" "train dcg" "bench scaling"
docs: setup
	@(echo "# Command-line reference"; echo; \
	  echo "Generated from \`tgg ... --help\` (\`make docs\`). Every command prints a one-line error and exits 2 on bad input; \`--json\` prints one JSON document on stdout."; \
	  for c in $(CLI_PAGES); do echo; echo "## tgg $$c"; echo; echo '```'; \
	  COLUMNS=100 TERM=dumb $(BIN)/tgg $$c --help 2>&1 | sed 's/[[:space:]]*$$//'; echo '```'; done) > docs/cli.md.tmp \
	  && mv docs/cli.md.tmp docs/cli.md && echo "wrote docs/cli.md"
