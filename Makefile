# Two commands do all the set-up on a fresh machine with Python 3.11:
#   make book   -> .venv with the pinned requirements, the package (editable), the HTML book
#   make test   -> the same bootstrap, the unit tests, then a clean book build as the
#                  integration test (every notebook executed from scratch, warnings are errors)
PYTHON ?= python3.11
VENV   := .venv
PY     := $(VENV)/bin/python
STAMP  := $(VENV)/.installed
JB_FLAGS := -W -n --keep-going

.PHONY: book test unit layers mutants mutants-sample book-clean chapter bench clean venv reproducible offline

$(STAMP): requirements.txt pyproject.toml tools/ipython_kernel_config.py
	@command -v $(PYTHON) >/dev/null 2>&1 || { echo "need $(PYTHON) on PATH (or make PYTHON=/path/to/python3.11)"; exit 1; }
	test -x $(PY) || $(PYTHON) -m venv $(VENV)
	$(PY) -m pip install --quiet --upgrade pip
	$(PY) -m pip install --quiet -r requirements.txt
	$(PY) -m pip install --quiet --no-deps -e .
	# every kernel of this venv: RuntimeWarnings are errors, glue refuses NaN (slidercrank._kernel)
	mkdir -p $(VENV)/etc/ipython && cp tools/ipython_kernel_config.py $(VENV)/etc/ipython/
	touch $(STAMP)

venv: $(STAMP)

# The HTML book, every notebook executed from scratch (no cache is reused): the notebooks run in
# parallel on every core (tools/build_book.py), then jupyter-book builds the pages from them.
book: $(STAMP)
	rm -rf _build
	$(PY) tools/build_book.py $(JB_FLAGS)
	@echo "book: open _build/html/index.html"

# The package's declared layers and no import cycles (contracts in pyproject.toml).
layers: $(STAMP)
	$(VENV)/bin/lint-imports --no-cache

unit: $(STAMP)
	$(PY) -m pytest -q -m "not book"

# The book tests leave a clean whole-book build in _build/html: its text is the first half of the
# reproducibility check (as make reproducible), the second clean build at the end is the other.
test: $(STAMP)
	$(VENV)/bin/lint-imports --no-cache
	$(PY) -m pytest -q -m "not book" --bad-input-report=.bad-input.json
	$(PY) tools/bad_input_coverage.py .bad-input.json
	$(PY) -m pytest -q -m book
	$(PY) tools/glued_values.py _build/html > .repro-1.json
	$(MAKE) --no-print-directory chapter CH=book/kinematics.md
	$(PY) benchmarks/run.py --quick
	rm -rf _build && $(PY) tools/build_book.py $(JB_FLAGS)
	$(PY) tools/glued_values.py _build/html > .repro-2.json
	$(PY) tools/glued_values.py --compare .repro-1.json .repro-2.json

# Rebuild one chapter quickly: make chapter CH=book/kinematics.md
chapter: $(STAMP)
	@test -n "$(CH)" || { echo "usage: make chapter CH=book/<chapter>.md"; exit 2; }
	$(PY) tools/build_chapter.py $(CH)

# Mutation score of the numerical core (configuration: [tool.mutmut] in pyproject.toml).
mutants: $(STAMP)
	rm -rf mutants
	$(VENV)/bin/mutmut run --max-children 2 || true
	$(VENV)/bin/mutmut results --all true > .mutants.txt || true
	$(PY) tools/mutation_score.py .mutants.txt

# A sampled mutation score of rod/ and pendulum/ (tools/mutation_sample.py: a seeded, stratified
# draw of mutants run by mutmut in a copy under _build/mutants-sample/, Wilson intervals).
mutants-sample: $(STAMP)
	$(PY) tools/mutation_sample.py prepare
	$(PY) tools/mutation_sample.py sample
	$(PY) tools/mutation_sample.py run
	$(PY) tools/mutation_sample.py score

bench: $(STAMP)
	$(PY) benchmarks/run.py --book

clean:
	rm -rf _build book/_static/data

# Two clean builds must render identical text (every glued number, table and caption).
reproducible: $(STAMP)
	rm -rf _build && $(PY) tools/build_book.py $(JB_FLAGS)
	$(PY) tools/glued_values.py _build/html > .repro-1.json
	rm -rf _build && $(PY) tools/build_book.py $(JB_FLAGS)
	$(PY) tools/glued_values.py _build/html > .repro-2.json
	$(PY) tools/glued_values.py --compare .repro-1.json .repro-2.json

# The book builds with no network once installed (loopback only, for the Jupyter kernel).
offline: $(STAMP)
	rm -rf _build
	unshare -n sh -c 'ip link set lo up && $(PY) tools/build_book.py $(JB_FLAGS)'
