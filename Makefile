# pnsim — build, test and benchmark.
#   make          build ./pnsim
#   make deps     install the Debian 12 packages the build and tests need
#   make run      the main job (installs deps first): the teapot on the machine
#   make demo     the arithmetic units and their test vectors
#   make test     every test: unit tests, the same under ASan+UBSan, CLI tests
#   make bench    benchmarks (never part of make test)

CC      ?= cc
CXX     ?= c++
OPT     ?= -O2
CFLAGS  := -std=c11 -Wall -Wextra -Werror $(OPT) -g -D_DEFAULT_SOURCE -Irtl_model -Isim
CXXFLAGS:= -std=c++17 -Wall -Wextra -Werror $(OPT) -g -Irtl_model -Isim
LDLIBS  := -lOpenImageIO -lOpenImageIO_Util -lgmp -lm -lpthread
TESTLIBS:= -lcmocka

DEB_PKGS := build-essential pkg-config libcmocka-dev libopenimageio-dev libgmp-dev

B        := build
SAN      := $(B)/san
SANFLAGS := -fsanitize=address,undefined -fno-sanitize-recover=all -fno-omit-frame-pointer

RTL_SRC  := $(sort $(wildcard rtl_model/*.c))
SIM_SRC  := $(sort $(filter-out sim/main.c,$(wildcard sim/*.c)))
CXX_SRC  := $(sort $(wildcard sim/*.cpp))
TEST_SRC := $(sort $(wildcard tests/test_*.c))
BENCH_SRC:= $(sort $(wildcard bench/bench_*.c))
HDRS     := $(wildcard rtl_model/*.h sim/*.h tests/*.h)

LIB_OBJ  = $(RTL_SRC:%.c=$(1)/%.o) $(SIM_SRC:%.c=$(1)/%.o) $(CXX_SRC:%.cpp=$(1)/%.o)
TESTS    := $(TEST_SRC:tests/%.c=$(B)/tests/%)
SANTESTS := $(TEST_SRC:tests/%.c=$(SAN)/tests/%)
BENCHES  := $(BENCH_SRC:bench/%.c=$(B)/bench/%)

.PHONY: all deps run demo test unit santest clitest bench clean
.DELETE_ON_ERROR:
.SECONDARY:

all: pnsim

# ---- dependencies -------------------------------------------------------
deps:
	@missing=""; for p in $(DEB_PKGS); do \
	  dpkg-query -W -f='$${Status}' $$p 2>/dev/null | grep -q "ok installed" || missing="$$missing $$p"; \
	done; \
	if [ -z "$$missing" ]; then exit 0; fi; \
	if [ "$$(id -u)" = 0 ]; then \
	  echo "make deps: installing$$missing"; \
	  apt-get update -qq && DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends$$missing >/dev/null || exit 1; \
	else \
	  echo "make deps: missing packages; run as root:"; \
	  echo "  apt-get install -y$$missing"; exit 1; \
	fi

# ---- objects ------------------------------------------------------------
$(B)/%.o: %.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) -c $< -o $@
$(B)/%.o: %.cpp $(HDRS)
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS) -c $< -o $@
$(SAN)/%.o: %.c $(HDRS)
	@mkdir -p $(dir $@)
	$(CC) $(CFLAGS) $(SANFLAGS) -c $< -o $@
$(SAN)/%.o: %.cpp $(HDRS)
	@mkdir -p $(dir $@)
	$(CXX) $(CXXFLAGS) $(SANFLAGS) -c $< -o $@

$(B)/libpn.a: $(call LIB_OBJ,$(B))
	@rm -f $@; ar rcs $@ $^
$(SAN)/libpn.a: $(call LIB_OBJ,$(SAN))
	@rm -f $@; ar rcs $@ $^

pnsim: $(B)/sim/main.o $(B)/libpn.a
	$(CXX) -o $@ $^ $(LDLIBS)

$(B)/tests/%: $(B)/tests/%.o $(B)/libpn.a
	$(CXX) -o $@ $^ $(LDLIBS) $(TESTLIBS)
$(SAN)/tests/%: $(SAN)/tests/%.o $(SAN)/libpn.a
	$(CXX) $(SANFLAGS) -o $@ $^ $(LDLIBS) $(TESTLIBS)
$(B)/bench/%: $(B)/bench/%.o $(B)/libpn.a
	$(CXX) -o $@ $^ $(LDLIBS)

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

unit: $(TESTS)
	@set -e; for t in $(TESTS); do echo "== $$t"; $$t; done

santest: $(SANTESTS)
	@set -e; for t in $(SANTESTS); do echo "== $$t (asan+ubsan)"; \
	  PNSIM_SAN=1 ASAN_OPTIONS=detect_leaks=1:abort_on_error=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 $$t; done

clitest: pnsim
	@bash tests/cli/run.sh ./pnsim

JOBS := $(shell nproc 2>/dev/null || echo 2)

test: deps
	@$(MAKE) --no-print-directory -j$(JOBS) pnsim $(TESTS) $(SANTESTS)
	@$(MAKE) --no-print-directory unit
	@$(MAKE) --no-print-directory santest
	@$(MAKE) --no-print-directory clitest

bench: deps
	@$(MAKE) --no-print-directory -j$(JOBS) pnsim $(BENCHES)
	@set -e; for b in $(BENCHES); do $$b; done
	@bash bench/run.sh ./pnsim

clean:
	rm -rf $(B) pnsim out
