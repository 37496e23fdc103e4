// SPDX-License-Identifier: GPL-3.0-or-later
// A fault-injection shim for LD_PRELOAD: makes the file system fail the way a
// full disk or a read-only directory does, without privileges. Only regular
// files are affected (never the pipes and terminals of stdout and stderr).
//
//   SC_FAIL_WRITE_AFTER=N   writes succeed for the first N bytes in all; the
//                           write that crosses N is cut short there, every
//                           later one fails
//   SC_FAIL_WRITE_CALL=N    the Nth write call (1-based) and all later fail
//   SC_FAIL_FSYNC=1         fsync() and fdatasync() fail
//   SC_FAIL_ERRNO=N         the errno of those failures (default ENOSPC)
//   SC_FAIL_SKIP=TEXT       files whose path contains TEXT are left alone
//   SC_FAIL_CREATE_IN=DIR   creating a file directly in DIR fails with EACCES,
//                           as in a read-only directory (root ignores modes)
//   SC_SLOW_WRITE=US        no fault, but a slow disk: each write moves at
//                           most 4 KiB (a short write, which callers must
//                           handle) and first sleeps US microseconds, so
//                           that a test can kill the process amid a save
//   SC_SLOW_WRITE_MARK=PATH that file is created when the first slow write
//                           starts: the save is under way
#define _GNU_SOURCE
#include <dlfcn.h>
#include <errno.h>
#include <fcntl.h>
#include <stdarg.h>
#include <stdio.h>
#include <stdlib.h>
#include <string.h>
#include <sys/stat.h>
#include <sys/uio.h>
#include <unistd.h>

static long long envNumber(const char *name)
{
    const char *v = getenv(name);
    return v && *v ? atoll(v) : -1;
}

static int failErrno(void)
{
    const long long e = envNumber("SC_FAIL_ERRNO");
    return e > 0 ? (int)e : ENOSPC;
}

/// A regular file the faults apply to.
static int isTarget(int fd)
{
    struct stat st;
    if (fd <= 2 || fstat(fd, &st) != 0 || !S_ISREG(st.st_mode))
        return 0;
    const char *skip = getenv("SC_FAIL_SKIP");
    if (!skip || !*skip)
        return 1;
    char link[64];
    char path[4096];
    snprintf(link, sizeof link, "/proc/self/fd/%d", fd);
    const ssize_t n = readlink(link, path, sizeof path - 1);
    if (n < 0)
        return 1;
    path[n] = 0;
    return strstr(path, skip) == NULL;
}

static long long sWritten; // bytes written to regular files so far
static long long sCalls;   // write calls to regular files so far

/// How many of @p size bytes the next write may write; -1 when it must fail.
static long long allowance(int fd, long long size)
{
    if (!isTarget(fd))
        return size;
    const long long call = __atomic_add_fetch(&sCalls, 1, __ATOMIC_SEQ_CST);
    const long long failCall = envNumber("SC_FAIL_WRITE_CALL");
    if (failCall > 0 && call >= failCall)
        return -1;
    const long long after = envNumber("SC_FAIL_WRITE_AFTER");
    if (after < 0)
        return size;
    const long long before = __atomic_fetch_add(&sWritten, size, __ATOMIC_SEQ_CST);
    if (before >= after)
        return -1;
    return before + size > after ? after - before : size;
}

#define NEXT(name) ((__typeof__(&name))dlsym(RTLD_NEXT, #name))

/// With SC_SLOW_WRITE: waits, says once that a save is under way, and
/// returns how much of @p size this write may move.
static long long slowDown(int fd, long long size)
{
    const long long us = envNumber("SC_SLOW_WRITE");
    if (us < 0 || !isTarget(fd))
        return size;
    static int marked;
    const char *mark = getenv("SC_SLOW_WRITE_MARK");
    if (mark && *mark && !__atomic_exchange_n(&marked, 1, __ATOMIC_SEQ_CST)) {
        const int m = NEXT(open)(mark, O_WRONLY | O_CREAT | O_CLOEXEC, 0644);
        if (m >= 0)
            close(m);
    }
    usleep((useconds_t)us);
    return size < 4096 ? size : 4096;
}

ssize_t write(int fd, const void *buf, size_t count)
{
    count = (size_t)slowDown(fd, (long long)count);
    const long long n = allowance(fd, (long long)count);
    if (n < 0) {
        errno = failErrno();
        return -1;
    }
    return NEXT(write)(fd, buf, (size_t)n);
}

ssize_t pwrite(int fd, const void *buf, size_t count, off_t offset)
{
    count = (size_t)slowDown(fd, (long long)count);
    const long long n = allowance(fd, (long long)count);
    if (n < 0) {
        errno = failErrno();
        return -1;
    }
    return NEXT(pwrite)(fd, buf, (size_t)n, offset);
}

ssize_t pwrite64(int fd, const void *buf, size_t count, off_t offset)
{
    return pwrite(fd, buf, count, offset);
}

ssize_t writev(int fd, const struct iovec *iov, int iovcnt)
{
    if (envNumber("SC_SLOW_WRITE") >= 0 && iovcnt > 0 && isTarget(fd))
        return write(fd, iov[0].iov_base, iov[0].iov_len); // a short write
    long long total = 0;
    for (int i = 0; i < iovcnt; ++i)
        total += (long long)iov[i].iov_len;
    long long n = allowance(fd, total);
    if (n < 0) {
        errno = failErrno();
        return -1;
    }
    if (n == total)
        return NEXT(writev)(fd, iov, iovcnt);
    ssize_t done = 0; // cut short: write what the allowance lets through
    for (int i = 0; i < iovcnt && n > 0; ++i) {
        const size_t part = (size_t)(n < (long long)iov[i].iov_len ? n : (long long)iov[i].iov_len);
        const ssize_t w = NEXT(write)(fd, iov[i].iov_base, part);
        if (w < 0)
            return done ? done : w;
        done += w;
        n -= w;
    }
    return done;
}

int fsync(int fd)
{
    if (envNumber("SC_FAIL_FSYNC") > 0 && isTarget(fd)) {
        errno = failErrno();
        return -1;
    }
    return NEXT(fsync)(fd);
}

int fdatasync(int fd)
{
    if (envNumber("SC_FAIL_FSYNC") > 0 && isTarget(fd)) {
        errno = failErrno();
        return -1;
    }
    return NEXT(fdatasync)(fd);
}

/// True when @p path names SC_FAIL_CREATE_IN itself (@p self) or an entry
/// directly inside it.
static int inDeniedDir(const char *path, int self)
{
    const char *dir = getenv("SC_FAIL_CREATE_IN");
    if (!dir || !*dir || !path)
        return 0;
    size_t n = strlen(dir);
    while (n > 1 && dir[n - 1] == '/')
        --n;
    if (strncmp(path, dir, n) != 0)
        return 0;
    if (self && (path[n] == 0 || (path[n] == '/' && path[n + 1] == 0)))
        return 1;
    return path[n] == '/' && path[n + 1] && !strchr(path + n + 1, '/');
}

/// Creating a file there: by name (O_CREAT) or unnamed in it (O_TMPFILE,
/// which QSaveFile uses on Linux before linking the file in).
static int createDenied(const char *path, int flags)
{
    if ((flags & O_TMPFILE) == O_TMPFILE)
        return inDeniedDir(path, 1);
    return (flags & O_CREAT) && inDeniedDir(path, 0);
}

int rename(const char *from, const char *to)
{
    if (inDeniedDir(from, 0) || inDeniedDir(to, 0)) {
        errno = EACCES;
        return -1;
    }
    return NEXT(rename)(from, to);
}

int renameat(int fromDir, const char *from, int toDir, const char *to)
{
    if (inDeniedDir(from, 0) || inDeniedDir(to, 0)) {
        errno = EACCES;
        return -1;
    }
    return NEXT(renameat)(fromDir, from, toDir, to);
}

int linkat(int fromDir, const char *from, int toDir, const char *to, int flags)
{
    if (inDeniedDir(to, 0)) {
        errno = EACCES;
        return -1;
    }
    return NEXT(linkat)(fromDir, from, toDir, to, flags);
}

static int openWith(const char *symbol, int dirfd, const char *path, int flags, mode_t mode)
{
    if (createDenied(path, flags)) {
        errno = EACCES;
        return -1;
    }
    if (dirfd == -1) {
        int (*next)(const char *, int, ...) = (int (*)(const char *, int, ...))dlsym(RTLD_NEXT, symbol);
        return next(path, flags, mode);
    }
    int (*next)(int, const char *, int, ...) =
        (int (*)(int, const char *, int, ...))dlsym(RTLD_NEXT, symbol);
    return next(dirfd, path, flags, mode);
}

static mode_t modeArgument(int flags, va_list ap)
{
    return (flags & (O_CREAT | O_TMPFILE)) ? (mode_t)va_arg(ap, int) : 0;
}

int open(const char *path, int flags, ...)
{
    va_list ap;
    va_start(ap, flags);
    const mode_t mode = modeArgument(flags, ap);
    va_end(ap);
    return openWith("open", -1, path, flags, mode);
}

int open64(const char *path, int flags, ...)
{
    va_list ap;
    va_start(ap, flags);
    const mode_t mode = modeArgument(flags, ap);
    va_end(ap);
    return openWith("open64", -1, path, flags, mode);
}

int openat(int dirfd, const char *path, int flags, ...)
{
    va_list ap;
    va_start(ap, flags);
    const mode_t mode = modeArgument(flags, ap);
    va_end(ap);
    return openWith("openat", dirfd, path, flags, mode);
}

int openat64(int dirfd, const char *path, int flags, ...)
{
    va_list ap;
    va_start(ap, flags);
    const mode_t mode = modeArgument(flags, ap);
    va_end(ap);
    return openWith("openat64", dirfd, path, flags, mode);
}
