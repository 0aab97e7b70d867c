# pnsim — build, test and benchmark.
#   make          build ./pnsim
#   make deps     install the Debian 12 packages the build and tests need
#   make run      the main job (installs deps first): the teapot on the machine
#   make demo     the arithmetic units and their test vectors
#   make test     every test: unit tests, the same under ASan+UBSan, CLI tests, HDL
#   make test-slurm  sharded sweeps on a private Slurm cluster (root)
#   make bench    benchmarks (never part of make test)
#   make hil-demo pnsim hil against the virtual GPIO chip, with gpioinfo
#   make test-errors  every row of docs/errors.md (bad input, message, exit)
#   make test-valgrind  a frame and a vector round trip under valgrind
#   make test-det  the same bits at -O0, -O2, sanitizers, 1/2/8 threads
#   make hdltest  the Verilog units (hdl/) on the model's vectors (in make test)
#   make fuzz     every libFuzzer target for FUZZ_S seconds (tests/fuzz/README.md)
#   make area     Yosys area of the Verilog units -> docs/area.csv, area.md
#   make paper    the paper's figures and claims -> paper/, docs/RESULTS.md

CC      ?= cc
CXX     ?= c++
OPT     ?= -O2
# Two layers: the modelled hardware (rtl_model/) sees only its own headers,
# so a sim/ header included there fails to build; the host (sim/, tests/,
# bench/) sees both, sim headers by folder ("setup/poly.h").
BASEFLAGS := -std=c11 -Wall -Wextra -Werror $(OPT) -g -D_DEFAULT_SOURCE
RTLFLAGS  := $(BASEFLAGS) -Irtl_model
CFLAGS    := $(BASEFLAGS) -Irtl_model -Isim
CXXFLAGS  := -std=c++17 -Wall -Wextra -Werror $(OPT) -g -Irtl_model -Isim
LDLIBS  := -lgmp -lgpiod -ljansson -lfreetype -lm -lpthread -ldl
# The image module (sim/report/image_oiio.h): the OpenImageIO shim alone,
# position independent, exporting one symbol (pnsim hands it the helpers
# it uses); pnsim loads it on the first image read or write.
MODULE  := pnsim-image.so
PICFLAGS:= -fPIC -fvisibility=hidden
MODSRC  := sim/report/image_oiio.cpp
MODLIBS := -lOpenImageIO -lOpenImageIO_Util
TESTLIBS:= -lcmocka

DEB_PKGS := build-essential pkg-config libcmocka-dev libopenimageio-dev libgmp-dev libgpiod-dev gpiod \
            valgrind
# tests/cli/t_view.sh reads images back with oiiotool
DEB_PKGS += openimageio-tools
# hdl/: Icarus (make test), Verilator (lint, make bench), Yosys and gnuplot
# (make area), GTKWave to look at the waveforms
DEB_PKGS += iverilog verilator yosys gnuplot-nox gtkwave
# text in legends and panel labels (sim/report/text.c, the only user)
DEB_PKGS += libfreetype-dev fonts-dejavu-core
# sweeps: JSON sidecars, plots (gnuplot-nox above), GNU parallel shards
DEB_PKGS += libjansson-dev parallel
# tests/cli/t_stream.sh compares stats JSON objects with python3's json
DEB_PKGS += python3
SLURM_PKGS := slurm-wlm munge

B        := build
SAN      := $(B)/san
SANFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

RTL_SRC  := $(sort $(wildcard rtl_model/*.c))
SIM_SRC  := $(sort $(filter-out sim/cli/main.c,$(wildcard sim/*/*.c)))
TEST_SRC := $(sort $(wildcard tests/test_*.c))
BENCH_SRC:= $(sort $(wildcard bench/bench_*.c))
RTL_HDRS := $(wildcard rtl_model/*.h)
HDRS     := $(RTL_HDRS) $(wildcard sim/*/*.h tests/*.h tests/hil/*.h)

RTL_OBJ  = $(RTL_SRC:%.c=$(1)/%.o)
SIM_OBJ  = $(SIM_SRC:%.c=$(1)/%.o)
MOD_OBJ  = $(patsubst %,$(1)/pic/%.o,$(basename $(MODSRC)))
TESTS    := $(TEST_SRC:tests/%.c=$(B)/tests/%)
SANTESTS := $(TEST_SRC:tests/%.c=$(SAN)/tests/%)
BENCHES  := $(BENCH_SRC:bench/%.c=$(B)/bench/%)

.PHONY: all deps deps-fuzz deps-slurm run demo test test-slurm test-errors test-valgrind test-det unit santest clitest hdltest area bench clean hil-demo fuzz fuzz-replay fuzz-seeds paper
.DELETE_ON_ERROR:
.SECONDARY:

all: pnsim $(MODULE)

# ---- dependencies -------------------------------------------------------
# $(call apt_install,NAME,PACKAGES): install the missing ones as root,
# else print the apt-get line and fail.
define apt_install
@missing=""; for p in $(2); do \
  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; \
done; \
if [ -z "$$missing" ]; then exit 0; fi; \
if [ "$$(id -u)" = 0 ]; then \
  echo "make $(1): installing$$missing"; \
  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends$$missing >/dev/null || exit 1; \
else \
  echo "make $(1): missing packages; run as root:"; \
  echo "  apt-get install -y$$missing"; exit 1; \
fi
endef

deps:
	$(call apt_install,deps,$(DEB_PKGS))

# make test-slurm's own packages: a private Slurm cluster needs both
deps-slurm:
	$(call apt_install,deps-slurm,$(SLURM_PKGS))

# ---- objects ------------------------------------------------------------
$(B)/rtl_model/%.o: rtl_model/%.c $(RTL_HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(RTLFLAGS) -c $< -o $@
$(SAN)/rtl_model/%.o: rtl_model/%.c $(RTL_HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(RTLFLAGS) $(SANFLAGS) -c $< -o $@
$(B)/%.o: %.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -c $< -o $@
$(B)/pic/%.o: %.cpp $(HDRS)
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS) $(PICFLAGS) -c $< -o $@
$(B)/pic/%.o: %.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(PICFLAGS) -c $< -o $@
$(SAN)/%.o: %.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(SANFLAGS) -c $< -o $@
$(SAN)/pic/%.o: %.cpp $(HDRS)
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS) $(PICFLAGS) $(SANFLAGS) -c $< -o $@
$(SAN)/pic/%.o: %.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(PICFLAGS) $(SANFLAGS) -c $< -o $@

$(B)/sim/report/text.o $(SAN)/sim/report/text.o: CFLAGS += -I/usr/include/freetype2

# librtl.a: the hardware alone, linked with nothing of sim/ (a reference
# from rtl_model into sim fails the librtl link check below).
$(B)/librtl.a: $(call RTL_OBJ,$(B))
	@rm -f $@; ar rcs $@ $^
	@echo 'int main(void) { return 0; }' | $(CC) -x c - -x none -o $(B)/librtl-check \
	  -Wl,--whole-archive $@ -Wl,--no-whole-archive -lm -lpthread
$(SAN)/librtl.a: $(call RTL_OBJ,$(SAN))
	@rm -f $@; ar rcs $@ $^
$(B)/libsim.a: $(call SIM_OBJ,$(B))
	@rm -f $@; ar rcs $@ $^
$(SAN)/libsim.a: $(call SIM_OBJ,$(SAN))
	@rm -f $@; ar rcs $@ $^

LIBS = $(1)/libsim.a $(1)/librtl.a

# the example pin map is assembled into pnsim (sim/hil/hil_example.c)
$(B)/sim/hil/hil_example.o $(SAN)/sim/hil/hil_example.o: docs/hil-pins.ini

# The module beside pnsim serves pnsim and build/tests/*; the sanitizer
# build of it in build/san/ serves build/san/tests/* (image.c searches the
# executable's folder and up to three above it).
$(MODULE): $(call MOD_OBJ,$(B))
	$(CXX) -shared -Wl,-z,defs -o $@ $^ $(MODLIBS)
$(SAN)/$(MODULE): $(call MOD_OBJ,$(SAN))
	$(CXX) -shared $(SANFLAGS) -Wl,-z,defs -o $@ $^ $(MODLIBS)

pnsim: $(B)/sim/cli/main.o $(call LIBS,$(B)) | $(MODULE)
	$(CC) -o $@ $^ $(LDLIBS)

$(B)/tests/%: $(B)/tests/%.o $(call LIBS,$(B)) | $(MODULE)
	$(CC) -o $@ $^ $(LDLIBS) $(TESTLIBS)
$(SAN)/tests/%: $(SAN)/tests/%.o $(call LIBS,$(SAN)) | $(SAN)/$(MODULE)
	$(CC) $(SANFLAGS) -o $@ $^ $(LDLIBS) $(TESTLIBS)
$(B)/bench/%: $(B)/bench/%.o $(call LIBS,$(B)) | $(MODULE)
	$(CC) -o $@ $^ $(LDLIBS)

# ---- the virtual GPIO chip of the hil tests (tests/hil, docs/hil.md) -------
# libvgpio.so is LD_PRELOADed beneath the real libgpiod; it carries its own
# position-independent copy of the device model and the units, with every
# symbol hidden but the interposed libc calls.
SHIM_SRC := tests/hil/vgpio_shim.c tests/hil/vgpio_bridge.c sim/hil/hil_dev.c sim/hil/hil_word.c \
            rtl_model/isqrt.c rtl_model/idiv.c rtl_model/imul.c
PIC      := $(B)/pic
SHIM     := $(B)/tests/hil/libvgpio.so
VGPIO    := $(B)/tests/hil/vgpio
$(PIC)/rtl_model/%.o: rtl_model/%.c $(RTL_HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(RTLFLAGS) $(PICFLAGS) -c $< -o $@
$(SHIM): $(SHIM_SRC:%.c=$(PIC)/%.o)
	@mkdir -p $(dir $@)
	$(CC) -shared -o $@ $^ -Wl,--no-undefined -ldl -lm
$(VGPIO): $(B)/tests/hil/vgpio.o $(B)/tests/hil/vgpio_bridge.o $(call LIBS,$(B))
	$(CC) -o $@ $^ $(LDLIBS)

# ---- jobs -----------------------------------------------------------------
# The main job: the paper's 504-triangle teapot drawn by the machine with
# exact and with linear normals, each checked against the reference.
run: deps
	@$(MAKE) --no-print-directory -j$(JOBS) pnsim
	@mkdir -p out
	./pnsim render --scene teapot --tess 3 --normals exact -o out/teapot_exact.png \
	  --exr out/teapot_exact.exr --stats out/teapot_exact_stats.txt --ref --diff out/teapot_exact_diff.png
	./pnsim render --scene teapot --tess 3 --normals linear -o out/teapot_linear.png \
	  --exr out/teapot_linear.exr --stats out/teapot_linear_stats.txt --ref --diff out/teapot_linear_diff.png
	./pnsim compare out/teapot_linear.exr out/teapot_exact.exr --diff out/linear_vs_exact.png | grep -E 'angle\.(max|mean|p99) '
	@echo "images, EXRs and stats are in out/ (linear_vs_exact.png: where Phong normals go wrong)"

demo: pnsim
	./pnsim demo

# Every test binary and CLI script runs under a time limit (seconds), so
# a hang fails the run and names the test.  The limits are ~50x what each
# takes on a quiet machine; the sanitizers run ~10x slower.
TEST_TIMEOUT ?= 300
SAN_TIMEOUT  ?= 900
CLI_TIMEOUT  ?= 900

unit: $(TESTS)
	@bash tests/run_tests.sh $(TEST_TIMEOUT) "" $(TESTS)

santest: $(SANTESTS)
	@PNSIM_SAN=1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  bash tests/run_tests.sh $(SAN_TIMEOUT) "(asan+ubsan)" $(SANTESTS)

clitest: pnsim $(SHIM) $(VGPIO)
	@PN_CLI_TIMEOUT=$(CLI_TIMEOUT) bash tests/cli/run.sh ./pnsim

# docs/errors.md, every row run and checked (tests/cli/errors.sh; ~150
# runs of pnsim, so its own target, called by .ci/run)
test-errors: pnsim
	@bash tests/cli/errors.sh ./pnsim $(JOBS)

# the frame and vector jobs under valgrind memcheck (tests/valgrind.sh;
# slow, so its own target, called by .ci/run)
test-valgrind: pnsim
	@bash tests/valgrind.sh ./pnsim

# the same bits at -O0, -O2, under ASan+UBSan and at 1, 2 and 8 threads
# (tests/determinism.sh; builds everything twice more, so its own target,
# called by .ci/run).  $(B)/pnsim is ./pnsim built into any build folder.
$(B)/pnsim: $(B)/sim/cli/main.o $(call LIBS,$(B))
	$(CXX) -o $@ $^ $(LDLIBS)
$(SAN)/pnsim: $(SAN)/sim/cli/main.o $(call LIBS,$(SAN))
	$(CXX) $(SANFLAGS) -o $@ $^ $(LDLIBS)
test-det: pnsim $(SAN)/pnsim
	@$(MAKE) --no-print-directory -j$(JOBS) B=$(B)/o0 OPT=-O0 $(B)/o0/pnsim
	@bash tests/determinism.sh ./pnsim $(B)/o0/pnsim $(SAN)/pnsim

# pnsim hil on the virtual chip, with gpioinfo showing the lines it holds.
hil-demo: deps
	@$(MAKE) --no-print-directory -j$(JOBS) pnsim $(SHIM) $(VGPIO)
	@bash tests/hil/demo.sh ./pnsim $(SHIM) $(VGPIO)
# test tools of tests/hdl: vectors from the C models (x-chain rows, renorm), the VCD comparer
HDLTOOLS := $(B)/tests/hdl/modelvec $(B)/tests/hdl/vcdcmp
$(B)/tests/hdl/%: $(B)/tests/hdl/%.o $(call LIBS,$(B))
	$(CXX) -o $@ $^ $(LDLIBS)

hdltest: pnsim $(HDLTOOLS) $(SHIM) $(VGPIO)
	@JOBS=$(JOBS) HDLTOOLS=$(B)/tests/hdl HILTOOLS=$(B)/tests/hil bash tests/hdl/run.sh ./pnsim

# Yosys area of the Verilog units over a grid of widths (a few minutes;
# not in make test): docs/area.csv, docs/area.md, docs/img/area_*.png
area: deps
	@JOBS=$(JOBS) bash hdl/area.sh docs

# ---- fuzzing (tests/fuzz/README.md) -------------------------------------
# Each tests/fuzz/fuzz_T.c calls one real parsing entry point.  make fuzz
# builds them with clang's libFuzzer (build/fuzz) and runs each FUZZ_S
# seconds on a copy of its corpus; make test replays the corpus through
# the same targets built with gcc and ASan+UBSan (replay.c's main).
FUZZ_S       ?= 60
FUZZ_TARGETS := $(patsubst tests/fuzz/fuzz_%.c,%,$(wildcard tests/fuzz/fuzz_*.c))
FZ           := $(B)/fuzz
FZFLAGS      := -fsanitize=fuzzer-no-link,address,undefined -fno-sanitize-recover=undefined -fno-omit-frame-pointer
FUZZ_PKGS    := clang libclang-rt-14-dev
REPLAYS      := $(FUZZ_TARGETS:%=$(SAN)/tests/fuzz/replay_%)
$(FZ)/sim/report/text.o: CFLAGS += -I/usr/include/freetype2

$(FZ)/rtl_model/%.o: rtl_model/%.c $(RTL_HDRS)
	@mkdir -p $(dir $@)
	clang $(RTLFLAGS) $(FZFLAGS) -c $< -o $@
$(FZ)/%.o: %.c $(HDRS)
	@mkdir -p $(dir $@)
	clang $(CFLAGS) $(FZFLAGS) -c $< -o $@
$(FZ)/%.o: %.cpp $(HDRS)
	@mkdir -p $(dir $@)
	clang++ $(CXXFLAGS) $(FZFLAGS) -c $< -o $@
$(patsubst tests/fuzz/%.c,$(FZ)/tests/fuzz/%.o,$(wildcard tests/fuzz/*.c)) \
$(patsubst tests/fuzz/%.c,$(SAN)/tests/fuzz/%.o,$(wildcard tests/fuzz/*.c)): tests/fuzz/fuzz.h
$(FZ)/libsim.a: $(call SIM_OBJ,$(FZ))
	@rm -f $@; ar rcs $@ $^
$(FZ)/librtl.a: $(call RTL_OBJ,$(FZ))
	@rm -f $@; ar rcs $@ $^
$(FZ)/fuzz_%: $(FZ)/tests/fuzz/fuzz_%.o $(FZ)/tests/fuzz/fuzz.o $(call LIBS,$(FZ))
	clang++ -fsanitize=fuzzer,address,undefined -o $@ $^ $(LDLIBS)
$(SAN)/tests/fuzz/replay_%: $(SAN)/tests/fuzz/fuzz_%.o $(SAN)/tests/fuzz/fuzz.o $(SAN)/tests/fuzz/replay.o $(call LIBS,$(SAN))
	$(CXX) $(SANFLAGS) -o $@ $^ $(LDLIBS)

deps-fuzz:
	$(call apt_install,deps-fuzz,$(FUZZ_PKGS))

fuzz: deps deps-fuzz
	@$(MAKE) --no-print-directory -j$(JOBS) $(FUZZ_TARGETS:%=$(FZ)/fuzz_%)
	@bash tests/fuzz/run.sh $(FZ) $(FUZZ_S) $(FUZZ_TARGETS)

# the seed corpus, regenerated (tests/fuzz/seeds.sh; regress-* files kept)
$(B)/tests/fuzz/mkstream: $(B)/tests/fuzz/mkstream.o $(call LIBS,$(B))
	$(CXX) -o $@ $^ $(LDLIBS)
fuzz-seeds: pnsim $(B)/tests/fuzz/mkstream
	@bash tests/fuzz/seeds.sh ./pnsim $(B)/tests/fuzz/mkstream

# every corpus file through its target, under ASan+UBSan (in make test)
fuzz-replay: $(REPLAYS)
	@ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
	  bash tests/fuzz/replay.sh $(SAN_TIMEOUT) $(SAN)/tests/fuzz $(FUZZ_TARGETS)

JOBS := $(shell nproc 2>/dev/null || echo 2)

# The paper's Figures 1-9 on the reference and the machine, its claims in
# numbers and exact-persp (docs/paper/paper.sh, a few minutes): paper/
# (not committed), docs/RESULTS.md and its images in docs/img/paper.
paper: deps
	@$(MAKE) --no-print-directory -j$(JOBS) pnsim
	@bash docs/paper/paper.sh ./pnsim paper docs/RESULTS.md docs/img/paper --jobs $(JOBS)

test: deps
	@$(MAKE) --no-print-directory -j$(JOBS) pnsim $(TESTS) $(SANTESTS) $(SHIM) $(VGPIO) $(HDLTOOLS) $(REPLAYS)
	@$(MAKE) --no-print-directory unit
	@$(MAKE) --no-print-directory santest
	@$(MAKE) --no-print-directory fuzz-replay
	@$(MAKE) --no-print-directory clitest
	@$(MAKE) --no-print-directory hdltest

# The HDL speed anchor (bench/b_hdl.sh): Verilated units and the C driver.
VL := $(B)/bench/vl
VLFLAGS := --cc --exe --build -O3 --x-assign fast --x-initial fast -Wno-WIDTH -Wno-UNUSED
define vl_model   # name, top, unit define, parameters, sources
$(VL)/$(1)/vrun: $(5) bench/hdl/vrun.cpp tests/hdl/vecfile.h
	@mkdir -p $(VL)/$(1)
	verilator $(VLFLAGS) -CFLAGS "-O2 -D$(3) -I$(CURDIR)/tests/hdl" $(4) --top-module $(2) \
	  $(addprefix $(CURDIR)/,$(5)) $(CURDIR)/bench/hdl/vrun.cpp -Mdir $(VL)/$(1) -o vrun >$(VL)/$(1).log
endef
$(eval $(call vl_model,sqrt32,isqrt,UNIT_SQRT,-GWIDTH=32 -GRADIX=2,hdl/isqrt.v))
$(eval $(call vl_model,div32,idiv,UNIT_DIV,-GWIDTH=32 -GFRAC=16 -GRADIX=2,hdl/idiv.v))
$(eval $(call vl_model,xchain,pee_xchain,UNIT_XCHAIN,-GWIDTH=96 -GDEG=9 -GR=128,hdl/pee_xchain.v))
HDLBENCH := $(VL)/sqrt32/vrun $(VL)/div32/vrun $(VL)/xchain/vrun $(B)/bench/hdl_crun $(HDLTOOLS)
$(B)/bench/hdl_crun: bench/hdl/crun.c tests/hdl/vecfile.h $(B)/librtl.a
	$(CC) $(CFLAGS) -Itests/hdl -o $@ $< $(B)/librtl.a -lm

# Sharded sweeps on a private one-node Slurm cluster (root; its own target:
# it starts daemons).  .ci/run runs it after make test.
test-slurm: deps deps-slurm
	@$(MAKE) --no-print-directory -j$(JOBS) pnsim
	@timeout -k 10 900 bash tests/slurm/run.sh ./pnsim

bench: deps
	@$(MAKE) --no-print-directory -j$(JOBS) pnsim $(BENCHES) $(SHIM) $(VGPIO) $(HDLBENCH)
	@set -e; for b in $(BENCHES); do $$b; done
	@bash bench/run.sh ./pnsim

clean:
	rm -rf $(B) pnsim $(MODULE) out
