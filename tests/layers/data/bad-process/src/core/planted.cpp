// A planted violation: the solver library starts no process (fork() in a comment is fine).
#include <sys/wait.h>
int planted() { return fork(); }
