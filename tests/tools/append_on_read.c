/* A fault for tests, preloaded (LD_PRELOAD) into the program under test: the first read(2) of
 * the file named by VFC_APPEND_ON_READ first appends a line to that file, as a recorder that is
 * still writing it would. Deterministic where a second process racing the reader is not. */
#define _GNU_SOURCE
#include <dlfcn.h>
#include <fcntl.h>
#include <limits.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <unistd.h>

ssize_t read(int fd, void* buf, size_t count) {
    static ssize_t (*real_read)(int, void*, size_t);
    static int done;
    if (!real_read) {
        void* next = dlsym(RTLD_NEXT, "read");
        memcpy(&real_read, &next, sizeof next); /* ISO C has no cast from object to function pointer */
    }
    const char* target = getenv("VFC_APPEND_ON_READ");
    if (!done && target) {
        char link[64], path[PATH_MAX], wanted[PATH_MAX];
        snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
        const ssize_t n = readlink(link, path, sizeof path - 1);
        if (n > 0 && realpath(target, wanted)) {
            path[n] = '\0';
            if (strcmp(path, wanted) == 0) {
                done = 1;
                const int out = open(target, O_WRONLY | O_APPEND);
                if (out >= 0) {
                    static const char line[] = "999,0,0,0,0,0,0,1\n";
                    if (write(out, line, sizeof line - 1) < 0) perror("append_on_read");
                    close(out);
                }
            }
        }
    }
    return real_read(fd, buf, count);
}
