/* cli.h — the command line: every "pnsim <command>" entry point, one
 * cli_*.c each, dispatched by main.c; options through util/opt.h, the
 * scene options shared by ref and render in sceneopt.h.  Each takes the
 * words after the command's name and returns the exit status (0 ok, 1 a
 * check failed, 2 bad usage or input). */
#ifndef CLI_H
#define CLI_H

int cli_vectors(int argc, char **argv); /* vectors gen | vectors verify */
int cli_trace(int argc, char **argv);   /* a unit's waveform as VCD */
int cli_demo(int argc, char **argv);    /* the units and their vectors (make demo) */
int cli_config(int argc, char **argv);  /* print the machine configuration */
int cli_render(int argc, char **argv);  /* a frame on the modelled machine */
int cli_machine(int argc, char **argv); /* the machine alone on a command-stream file */
int cli_compare(int argc, char **argv); /* compare two EXR renders */
int cli_ref(int argc, char **argv);     /* double-precision reference render */
int cli_sweep(int argc, char **argv);   /* sweep | sweep merge | sweep optimize */
int cli_plot(int argc, char **argv);    /* a sweep's CSV as PNGs (gnuplot) */
int cli_hil(int argc, char **argv);     /* play vectors to a device over GPIO */
int cli_table1(int argc, char **argv);  /* the paper's Table 1, verified */
int cli_paper(int argc, char **argv);   /* the tools of make paper */

#endif
