# twin: the two commands a user needs are `make demo` and `make test`.
PY ?= python3.11
VENV := .venv
BIN := $(VENV)/bin
export DRAKE_ALLOW_NETWORK := none
export HF_HUB_OFFLINE := 1
export TRANSFORMERS_OFFLINE := 1
export MPLBACKEND := Agg

.PHONY: install demo test lint format bench notebook clean

# The venv is rebuilt when the project's dependencies change.
$(BIN)/twin: pyproject.toml
	@command -v $(PY) >/dev/null 2>&1 || { echo "needs $(PY) on PATH (set PY=...)"; exit 1; }
	test -d $(VENV) || $(PY) -m venv $(VENV)
	$(BIN)/python -m pip install -q --upgrade pip
	$(BIN)/python -m pip install -q -e ".[test]"
	@touch $(BIN)/twin

install: $(BIN)/twin

# JupyterLab comes with the optional `notebook` extra, installed on the first `make notebook`.
$(BIN)/jupyter-lab: $(BIN)/twin
	$(BIN)/python -m pip install -q -e ".[test,notebook]"
	@touch $(BIN)/jupyter-lab

demo: install
	$(BIN)/twin run --sim --scene examples/scenes/eggplant_and_plate.yaml \
	  --instruction "put the eggplant on the right of the plate" --html demo.html

lint: install
	$(BIN)/ruff check twin tests benchmarks
	$(BIN)/ruff format --check twin tests benchmarks
	$(BIN)/lint-imports --no-cache

format: install
	$(BIN)/ruff format twin tests benchmarks
	$(BIN)/ruff check --fix twin tests benchmarks

test: install lint
	$(BIN)/python -m pytest

# (--allow-root: JupyterLab refuses root without it, as in a container.)
notebook: $(BIN)/jupyter-lab
	$(BIN)/jupyter lab --notebook-dir=notebooks $(if $(filter 0,$(shell id -u)),--allow-root)

bench: install
	$(BIN)/twin bench benchmarks/paper --out bench_out --methods random,geometric,no-reference,reference

clean:
	rm -rf $(VENV) bench_out demo.html .pytest_cache
