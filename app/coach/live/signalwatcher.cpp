// SPDX-License-Identifier: GPL-3.0-or-later
#include "app/coach/live/signalwatcher.h"

#include <QSocketNotifier>

#include <csignal>
#include <sys/socket.h>
#include <unistd.h>

namespace sc::cli {

namespace {

int gPair[2] = {-1, -1}; ///< [0] read on the event loop, [1] written by the handler

void onSignal(int signal)
{
    const char byte = char(signal);
    // Async-signal-safe: a write, nothing else. A full pipe means a signal
    // is already waiting to be read, which is enough.
    [[maybe_unused]] const ssize_t n = ::write(gPair[1], &byte, 1);
}

bool install(int signal, void (*handler)(int))
{
    struct sigaction action = {};
    action.sa_handler = handler;
    sigemptyset(&action.sa_mask);
    action.sa_flags = SA_RESTART;
    return ::sigaction(signal, &action, nullptr) == 0;
}

} // namespace

SignalWatcher::SignalWatcher(QObject *parent) : QObject(parent)
{
    if (gPair[0] >= 0 || ::socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, gPair) != 0)
        return;
    mOwner = true;
    if (!install(SIGTERM, onSignal) || !install(SIGINT, onSignal))
        return;
    mNotifier = new QSocketNotifier(gPair[0], QSocketNotifier::Read, this);
    connect(mNotifier, &QSocketNotifier::activated, this, &SignalWatcher::readSignal);
}

SignalWatcher::~SignalWatcher()
{
    if (!mOwner)
        return;
    install(SIGTERM, SIG_DFL);
    install(SIGINT, SIG_DFL);
    for (int &fd : gPair) {
        if (fd >= 0)
            ::close(fd);
        fd = -1;
    }
}

QString SignalWatcher::name(int signal)
{
    return signal == SIGTERM  ? QStringLiteral("SIGTERM")
           : signal == SIGINT ? QStringLiteral("SIGINT")
                              : QStringLiteral("signal %1").arg(signal);
}

void SignalWatcher::readSignal()
{
    char byte = 0;
    if (::read(gPair[0], &byte, 1) == 1)
        emit received(int(byte));
}

} // namespace sc::cli
