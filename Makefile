# exo_gait: `make demo` runs the main job, `make test` the test suite; both set up .venv first.
PY ?= python3
VENV := .venv
BIN := $(VENV)/bin
STAMP := $(VENV)/.installed
TEST_STAMP := $(VENV)/.test-installed

.PHONY: venv test-venv demo test lint bench bench-tests colcon bags clean

CONDITIONS := healthy short_hamstring weak_hamstring weak_iliopsoas short_hamstring_0.9 \
	weak_hamstring_0.4 weak_hamstring_0.8+short_hamstring_0.9 short_iliopsoas_0.7

venv: $(STAMP)

$(STAMP): requirements.txt setup.py
	test -x $(BIN)/python || $(PY) -m venv $(VENV)
	$(BIN)/pip install -q --upgrade pip
	$(BIN)/pip install -q -r requirements.txt
	$(BIN)/pip install -q --no-deps --no-build-isolation -e .
	touch $(STAMP)

# what the tests, lint and the sweep add: requirements-test.txt (and -cluster.txt), over the runtime
test-venv: $(TEST_STAMP)

$(TEST_STAMP): $(STAMP) requirements-test.txt requirements-cluster.txt
	$(BIN)/pip install -q -r requirements-test.txt
	touch $(TEST_STAMP)

demo: venv
	$(BIN)/exo-gait demo

# Both cores in parallel, then the `serial` tests (a CPU hog on both cores) alone, beside no other test.
test: test-venv
	$(BIN)/python -m pytest -q -n 2 -m "not benchmark and not serial" tests
	$(BIN)/python -m pytest -q -m "serial and not benchmark" tests

# Lint only (ruff.toml: pycodestyle errors/warnings, pyflakes, import order); never reformats.
lint: test-venv
	$(BIN)/ruff check .

bench-tests: test-venv
	$(BIN)/python -m pytest -q -m benchmark tests

bench: venv
	$(BIN)/exo-gait bench sim

colcon: test-venv
	rm -rf /tmp/exo_gait_ws && mkdir -p /tmp/exo_gait_ws/src && ln -s $(CURDIR) /tmp/exo_gait_ws/src/exo_gait
	cd /tmp/exo_gait_ws && $(CURDIR)/$(BIN)/colcon build --symlink-install

# The committed gait bags of a physics (default: params/physics.yaml's default; `make bags PHYSICS=hyfydy`):
# each condition walking 30 s under that physics' reflex set, into its `bags:` folder, replacing what is there.
PHYSICS ?= $(shell $(BIN)/python -c "from exo_gait.physics.hyfydy import physics_table; print(physics_table()['default'])")
bags: venv
	d=$$($(BIN)/python -c "from exo_gait.physics.hyfydy import physics_products; print(physics_products('$(PHYSICS)').bags)") && \
	mkdir -p $$d && for c in $(CONDITIONS); do rm -rf $$d/$$c && \
	$(BIN)/exo-gait walk --physics $(PHYSICS) --condition $$c --duration 30 --record $$d/$$c --json > $$d/$$c.json || exit 1; done

clean:
	rm -rf $(VENV) build install log *.egg-info
