# tanksim: set-up and the two quick-start jobs. Everything goes into a local
# virtual environment (.venv) built from the project's own pyproject files.
#   make demo   set up, then run the paper's braking study (default backend)
#   make test   set up, then run the test suite
PYTHON ?= python3
VENV   := .venv
BIN    := $(VENV)/bin
STAMP  := $(VENV)/.installed-stamp
OUT    ?= out

PYPROJECTS := pyproject.toml plugins/pendulum/pyproject.toml plugins/vof/pyproject.toml viz/pyproject.toml

.PHONY: setup demo test bench clean clean-cache

setup: $(STAMP)

$(STAMP): $(PYPROJECTS)
	$(PYTHON) -m venv $(VENV)
	$(BIN)/python -m pip install --quiet --upgrade pip
	$(BIN)/python -m pip install --quiet -e ".[test]" -e plugins/pendulum -e plugins/vof -e "viz[test]"
	touch $(STAMP)

demo: $(STAMP)
	$(BIN)/tanksim paper --out $(OUT)/paper --workers 2

test: $(STAMP)   # -rs lists every skip with its reason (with CI=true a skip fails the run: conftest.py); the 15 slowest tests last
	$(BIN)/python -m pytest -q -rs --durations=15

bench: $(STAMP)
	for b in benchmarks/bench_*.py; do echo "== $$b"; $(BIN)/python $$b || exit 1; done

clean:   # the environment only; results in $(OUT) stay
	rm -rf $(VENV)

clean-cache:   # numba's compiled kernels (rebuilt on the next run); see README "Troubleshooting"
	find . -path ./$(VENV) -prune -o -path '*/__pycache__/*.nb[ic]' -print -delete
