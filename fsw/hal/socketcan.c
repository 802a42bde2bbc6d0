/**
 * socketcan.c - SocketCAN transport (DESIGN.md sec 5). Linux AF_CAN raw sockets.
 * This file and node_main.c are the only flight-side code allowed to touch the OS.
 */
#include "fsw_socketcan.h"

#include <errno.h>
#include <linux/can.h>
#include <linux/can/raw.h>
#include <net/if.h>
#include <poll.h>
#include <string.h>
#include <sys/ioctl.h>
#include <sys/socket.h>
#include <unistd.h>

int fsw_socketcan_open(const char *ifname)
{
    struct ifreq ifr;
    struct sockaddr_can addr;
    int fd;
    int rcvbuf = 4 * 1024 * 1024;

    if (ifname == NULL || strlen(ifname) >= sizeof(ifr.ifr_name)) {
        errno = EINVAL;
        return -1;
    }
    fd = socket(PF_CAN, SOCK_RAW, CAN_RAW);
    if (fd < 0) {
        return -1;
    }
    (void)setsockopt(fd, SOL_SOCKET, SO_RCVBUF, &rcvbuf, (socklen_t)sizeof(rcvbuf));
    memset(&ifr, 0, sizeof(ifr));
    memcpy(ifr.ifr_name, ifname, strlen(ifname));
    if (ioctl(fd, SIOCGIFINDEX, &ifr) < 0) {
        (void)close(fd);
        return -1;
    }
    memset(&addr, 0, sizeof(addr));
    addr.can_family = AF_CAN;
    addr.can_ifindex = ifr.ifr_ifindex;
    if (bind(fd, (struct sockaddr *)(void *)&addr, (socklen_t)sizeof(addr)) < 0) {
        (void)close(fd);
        return -1;
    }
    return fd;
}

int fsw_socketcan_send(int fd, const fsw_can_frame_t *frame)
{
    struct can_frame cf;
    unsigned int tries;

    if (frame == NULL || frame->dlc > FSW_CAN_MAX_DLC) {
        errno = EINVAL;
        return -1;
    }
    memset(&cf, 0, sizeof(cf));
    cf.can_id = frame->id & CAN_SFF_MASK;
    cf.can_dlc = frame->dlc;
    memcpy(cf.data, frame->data, frame->dlc);
    for (tries = 0u; tries < 100000u; ++tries) {
        ssize_t n = write(fd, &cf, sizeof(cf));
        if (n == (ssize_t)sizeof(cf)) {
            return 0;
        }
        if (n < 0 && (errno == ENOBUFS || errno == EAGAIN || errno == EINTR)) {
            struct pollfd p;
            p.fd = fd;
            p.events = POLLOUT;
            p.revents = 0;
            (void)poll(&p, 1, 1);
            continue;
        }
        return -1;
    }
    errno = ENOBUFS;
    return -1;
}

int fsw_socketcan_recv(int fd, fsw_can_frame_t *frame, int timeout_ms)
{
    struct pollfd p;
    struct can_frame cf;
    ssize_t n;
    int r;

    for (;;) {
        p.fd = fd;
        p.events = POLLIN;
        p.revents = 0;
        r = poll(&p, 1, timeout_ms);
        if (r < 0 && errno == EINTR) {
            continue;
        }
        if (r <= 0) {
            return r; /* 0 timeout, -1 error */
        }
        n = read(fd, &cf, sizeof(cf));
        if (n < 0 && errno == EINTR) {
            continue;
        }
        if (n != (ssize_t)sizeof(cf)) {
            return -1;
        }
        if ((cf.can_id & (CAN_EFF_FLAG | CAN_RTR_FLAG | CAN_ERR_FLAG)) != 0u) {
            continue; /* only classic data frames with standard IDs are part of the ICD */
        }
        frame->id = cf.can_id & CAN_SFF_MASK;
        frame->dlc = (cf.can_dlc <= FSW_CAN_MAX_DLC) ? cf.can_dlc : (uint8_t)FSW_CAN_MAX_DLC;
        memset(frame->data, 0, sizeof(frame->data));
        memcpy(frame->data, cf.data, frame->dlc);
        return 1;
    }
}

void fsw_socketcan_close(int fd)
{
    if (fd >= 0) {
        (void)close(fd);
    }
}
