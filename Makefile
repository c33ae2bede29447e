# landsim: the two commands a user types first (README.md), and a few helpers.
BUILD    ?= build
JOBS     ?= $(shell nproc)
SCENARIO ?= deploy/scenarios/demo.yaml
OUT      ?= runs/demo
PYTHON   ?= /usr/bin/python3   # Debian's, with python3-matplotlib (deploy/install-deps)

FUZZ_BUILD   ?= build-fuzz
FUZZ_SECONDS ?= 120

.PHONY: deps configure build test demo demo-ship bench clean docs-plots fuzz-build fuzz

deps:
	deploy/install-deps

configure: deps
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release \
	  $(if $(shell command -v ccache),-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)

build: configure
	cmake --build $(BUILD) -j $(JOBS)

# After the suite, pass or fail, the shared-memory segments and ports of the processes its fault tests killed (Fast DDS
# cannot remove those of a SIGKILLed process: 2.2 GB of /dev/shm after a day of suites): `fastdds shm clean` removes only
# segments no live process holds (docs/runtime.md "Behaviour under trouble").
test: build fuzz-build
	ctest --test-dir $(BUILD) --output-on-failure -j $(JOBS); status=$$?; fastdds shm clean > /dev/null || true; exit $$status
	ctest --test-dir $(FUZZ_BUILD) --output-on-failure -j $(JOBS)

# The libFuzzer targets (tests/fuzz, docs/scenario-file.md "Fuzzing"): a build of their own with clang, of only the
# libraries they need; `make fuzz` runs each for FUZZ_SECONDS, keeping its corpus in $(FUZZ_BUILD)/corpus/.
fuzz-build: deps
	CC=clang-14 CXX=clang++-14 cmake -S tests/fuzz -B $(FUZZ_BUILD) \
	  $(if $(shell command -v ccache),-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
	cmake --build $(FUZZ_BUILD) -j $(JOBS)

fuzz: fuzz-build
	FUZZ_SECONDS=$(FUZZ_SECONDS) ctest --test-dir $(FUZZ_BUILD) --output-on-failure -j $(JOBS)

# --force: a second `make demo` replaces the first one's run folder (docs/runtime.md "The run folder").
demo: build
	$(BUILD)/bin/landsim run $(SCENARIO) --out $(OUT) --force
	@echo "report: $$($(BUILD)/bin/landsim report $(OUT))"

# The landing on the moving deck (docs/ship-landing.md): three variants, the ship service, about 75 s.
demo-ship: build
	$(BUILD)/bin/landsim run deploy/scenarios/ship_landing.yaml --out runs/ship_landing --force
	@echo "report: $$($(BUILD)/bin/landsim report runs/ship_landing)"

bench: build
	$(BUILD)/tests/bench/bench_plant
	$(BUILD)/tests/bench/bench_guidance
	$(BUILD)/tests/bench/bench_optim
	$(BUILD)/tests/bench/bench_trajopt 1000
	tests/bench/in_process.sh $(BUILD)
	tests/bench/distributed.sh $(BUILD)
	tests/bench/many_vehicles.sh $(BUILD)
	tests/bench/hosts.sh $(BUILD)

clean:
	rm -rf $(BUILD)

# The plots of docs/validation-airframe.md and docs/atmosphere.md, from fresh runs.
LANDSIM := $(BUILD)/bin/landsim
docs-plots: build
	$(LANDSIM) run --in-process deploy/scenarios/default.yaml --out $(BUILD)/docs-runs/default --force
	$(LANDSIM) run --in-process deploy/scenarios/h1.yaml --out $(BUILD)/docs-runs/h1 --force
	-$(LANDSIM) run --in-process deploy/scenarios/h1_seed_elevator.yaml --out $(BUILD)/docs-runs/h1_seed --force
	$(LANDSIM) run --in-process deploy/scenarios/turbulence.yaml --out $(BUILD)/docs-runs/turbulence --force
	$(LANDSIM) trim deploy/aircraft/b747-100.yaml --config approach_flaps20 --airspeed 85.0735 \
	  --modes-csv $(BUILD)/docs-runs/modes_condition2.csv
	$(LANDSIM) design deploy/aircraft/b747-100.yaml --config approach_flaps20 --airspeed 85.0735 \
	  --responses-csv $(BUILD)/docs-runs/design_responses.csv
	$(PYTHON) docs/tools/plot_autopilot_design.py --responses $(BUILD)/docs-runs/design_responses.csv \
	  --out docs/img/autopilot-design-steps.png
	$(LANDSIM) run --in-process deploy/scenarios/autoland.yaml --out $(BUILD)/docs-runs/autoland --force
	$(LANDSIM) run --in-process deploy/scenarios/autoland_turbulence.yaml --out $(BUILD)/docs-runs/autoland_turbulence --force
	$(PYTHON) docs/tools/plot_autoland.py --runs calm=$(BUILD)/docs-runs/autoland \
	  turbulence=$(BUILD)/docs-runs/autoland_turbulence --out docs/img/autoland.png
	rm -f $(BUILD)/docs-runs/captures.csv
	LANDSIM_CAPTURES_CSV=$(BUILD)/docs-runs/captures.csv $(BUILD)/tests/unit/test_control --gtest_filter='LocalizerCapture.*'
	$(PYTHON) docs/tools/plot_captures.py --tracks $(BUILD)/docs-runs/captures.csv --out docs/img/localizer-captures.png
	rm -f $(BUILD)/docs-runs/capture_grid.csv
	LANDSIM_CAPTURE_GRID_CSV=$(BUILD)/docs-runs/capture_grid.csv $(BUILD)/tests/unit/test_sim --gtest_filter='Autoland.TheLocalizerCaptureGrid'
	$(PYTHON) docs/tools/plot_capture_grid.py --tracks $(BUILD)/docs-runs/capture_grid.csv --out docs/img/capture-grid.png
	rm -f $(BUILD)/docs-runs/ship_guidance.csv
	LANDSIM_SHIP_GUIDANCE_CSV=$(BUILD)/docs-runs/ship_guidance.csv $(BUILD)/tests/unit/test_control --gtest_filter='ShipLine*'
	$(PYTHON) docs/tools/plot_ship_guidance.py --tracks $(BUILD)/docs-runs/ship_guidance.csv --out docs/img/ship-guidance.png
	rm -f $(BUILD)/docs-runs/deck_landing.csv
	LANDSIM_DECK_LANDING_CSV=$(BUILD)/docs-runs/deck_landing.csv $(BUILD)/tests/unit/test_sim --gtest_filter='DeckLanding.*'
	$(PYTHON) docs/tools/plot_ship_landing.py --tracks $(BUILD)/docs-runs/deck_landing.csv --out docs/img/ship-landing.png
	$(LANDSIM) run deploy/scenarios/ship_landing_sea_state_4.yaml --out $(BUILD)/docs-runs/ship_sea_state_4 --force --quiet
	$(PYTHON) docs/tools/plot_deck_motion.py --run $(BUILD)/docs-runs/ship_sea_state_4 --out docs/img/deck-motion.png
	$(LANDSIM) flare-zone deploy/scenarios/pilot_landing.yaml --chart-csv $(BUILD)/docs-runs/flare_zone.csv --chart-points 12
	$(PYTHON) docs/tools/plot_flare_zone.py --zones $(BUILD)/docs-runs/flare_zone.csv --out docs/img/flare-zone.png
	LANDSIM_GLIDESLOPE_CAPTURE_CSV=$(BUILD)/docs-runs/glideslope_capture.csv $(BUILD)/tests/unit/test_sim \
	  --gtest_filter='AnthropocentricCapture.*'
	$(PYTHON) docs/tools/plot_glideslope_capture.py --captures $(BUILD)/docs-runs/glideslope_capture.csv \
	  --out docs/img/glideslope-capture.png
	$(LANDSIM) takeover-study deploy/scenarios/takeover_study.yaml --csv $(BUILD)/docs-runs/takeover_study.csv
	$(PYTHON) docs/tools/plot_takeover.py --study $(BUILD)/docs-runs/takeover_study.csv --out docs/img/takeover-study.png
	$(PYTHON) docs/tools/plot_airframe.py --runs $(BUILD)/docs-runs --modes $(BUILD)/docs-runs/modes_condition2.csv \
	  --out docs/img
