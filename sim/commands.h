/* commands.h — every "pnsim <command>" entry point.  Each takes the words
 * after the command's name and returns the exit status (0 ok, 1 a check
 * failed, 2 bad usage or input). */
#ifndef COMMANDS_H
#define COMMANDS_H

int cmd_vectors(int argc, char **argv); /* vectors gen | vectors verify */
int cmd_demo(int argc, char **argv);    /* make run's demonstration */
int cmd_config(int argc, char **argv);
int cmd_render(int argc, char **argv);  /* a frame on the modelled machine */  /* print the machine configuration */
int cmd_compare(int argc, char **argv); /* compare two EXR renders */
int cmd_ref(int argc, char **argv);     /* double-precision reference render */

#endif
