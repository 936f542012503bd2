# The README's two commands: `make demo` runs the thesis's scenario suite with the crash video,
# `make test` builds and passes every test. Both install what they need first.
BUILD ?= build
JOBS ?= $(shell nproc)
# The fuzz targets' clang tree (README "Fuzzing"); `make test` runs each FUZZ_SMOKE_SECONDS,
# `make fuzz` FUZZ_SECONDS, keeping its corpus and findings in FUZZ_OUT.
FUZZ_BUILD ?= $(BUILD)/fuzz
FUZZ_SMOKE_SECONDS ?= 20
FUZZ_SECONDS ?= 600
FUZZ_OUT ?= fuzz-out

.PHONY: setup build fuzz-build test fuzz demo bench clean

setup:
	./tools/setup.sh

build: setup
	cmake -S . -B $(BUILD) -DCMAKE_BUILD_TYPE=Release
	cmake --build $(BUILD) -j $(JOBS)

fuzz-build: setup
	cmake -S . -B $(FUZZ_BUILD) -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_COMPILER=clang++ -DLTSIM_FUZZ=ON
	cmake --build $(FUZZ_BUILD) -j $(JOBS) --target fuzz

test: build fuzz-build
	cd $(BUILD) && ctest --output-on-failure -j $(JOBS)
	rm -rf $(FUZZ_BUILD)/smoke
	./tests/fuzz/run.sh $(FUZZ_BUILD) $(BUILD)/ltsim $(FUZZ_SMOKE_SECONDS) $(FUZZ_BUILD)/smoke

fuzz: build fuzz-build
	./tests/fuzz/run.sh $(FUZZ_BUILD) $(BUILD)/ltsim $(FUZZ_SECONDS) $(FUZZ_OUT)

demo: build
	./tools/demo.sh $(BUILD)

bench: build
	./tools/bench.sh $(BUILD)

clean:
	rm -rf $(BUILD)
