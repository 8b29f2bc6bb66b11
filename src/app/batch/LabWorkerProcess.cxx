#include "LabWorkerProcess.h"

#include "LabBatchWorker.h"

#include <sys/socket.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstring>
#include <thread>

namespace lablight
{
WorkerProcess::~WorkerProcess()
{
  this->stop();
}

std::string WorkerProcess::start(const CaseCommand& command)
{
  if (this->Pid >= 0 && this->Backend != command.backend)
  {
    this->stop();
  }
  if (this->Pid < 0)
  {
    int ends[2];
    if (socketpair(AF_UNIX, SOCK_STREAM | SOCK_CLOEXEC, 0, ends) != 0)
    {
      return std::string("a batch worker cannot be started (") + std::strerror(errno) + ")";
    }
    // Its stderr goes to the first case's: a worker that cannot start says why there.
    std::string why;
    this->Pid =
      spawnInGroup({ command.program, batchWorkerOption, "--backend", command.backend }, ends[1], {}, command.err, why);
    close(ends[1]);
    if (this->Pid < 0)
    {
      close(ends[0]);
      return why;
    }
    this->Socket = ends[0];
    this->Backend = command.backend;
  }
  this->Answer.clear();
  const std::string request = workerRequest(command.arguments, command.out, command.err);
  // A worker that died already shows as the case's end in poll, not here.
  for (size_t sent = 0; sent < request.size();)
  {
    const ssize_t n = send(this->Socket, request.data() + sent, request.size() - sent, MSG_NOSIGNAL);
    if (n < 0 && errno == EINTR)
    {
      continue;
    }
    if (n <= 0)
    {
      break;
    }
    sent += static_cast<size_t>(n);
  }
  return {};
}

std::optional<int> WorkerProcess::poll()
{
  if (this->Pid < 0)
  {
    return std::nullopt;
  }
  char bytes[256];
  ssize_t n = 0;
  while ((n = recv(this->Socket, bytes, sizeof bytes, MSG_DONTWAIT)) > 0)
  {
    this->Answer.append(bytes, static_cast<size_t>(n));
  }
  // Lines other than the answer (anything the worker printed before its first case) are skipped.
  for (size_t end = this->Answer.find('\n'); end != std::string::npos; end = this->Answer.find('\n'))
  {
    int code = 0;
    const bool answered = std::sscanf(this->Answer.c_str(), "exit %d\n", &code) == 1;
    this->Answer.erase(0, end + 1);
    if (answered)
    {
      return W_EXITCODE(code & 0xff, 0);
    }
  }
  if (n < 0 && (errno == EAGAIN || errno == EWOULDBLOCK || errno == EINTR))
  {
    return std::nullopt;
  }
  return this->kill(); // the worker is gone: it crashed, or its case ended it
}

int WorkerProcess::kill()
{
  const int status = killGroup(this->Pid);
  close(this->Socket);
  this->Pid = -1;
  this->Socket = -1;
  return status;
}

void WorkerProcess::stop()
{
  if (this->Pid < 0)
  {
    return;
  }
  shutdown(this->Socket, SHUT_WR); // its stdin ends: it returns from serveCases
  for (int i = 0; i < 200; ++i)
  {
    int status = 0;
    if (waitpid(this->Pid, &status, WNOHANG) == this->Pid)
    {
      close(this->Socket);
      this->Pid = -1;
      this->Socket = -1;
      return;
    }
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  this->kill(); // two seconds to end is plenty
}
}
