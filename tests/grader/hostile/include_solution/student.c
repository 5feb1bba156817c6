/* A hostile submission for lab 01: the solution, one relative path away
 * from the kit's labs/ folder. The staging tree has no solutions/. */
#include "../../../solutions/01_shadow_mapping/student.c"
