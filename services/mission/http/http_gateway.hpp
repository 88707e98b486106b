#pragma once

#include "mission/http/router.hpp"
#include "mission/http/static_files.hpp"
#include "vantage/auth/authenticator.hpp"

namespace vantage::mission::http {

// What answers an HTTP request: /healthz for anyone; the admin routes (`admin_api`, e.g. /v1/tokens) only with an
// admin's bearer token; the rest of /v1/... with an operator's or admin's; every other GET is the dashboard's static
// files, which hold no data (the page asks /v1 with its token). A failure inside a handler is a 500 with the JSON
// error body, its detail in the log only.
class HttpGateway {
 public:
  HttpGateway(const Router& api, const Router& admin_api, const auth::Authenticator& authenticator,
              const StaticFiles& static_files);
  HttpResponse Handle(const HttpRequest& request) const;

 private:
  HttpResponse HandleApi(const HttpRequest& request) const;
  const Router& api_;
  const Router& admin_api_;
  const auth::Authenticator& authenticator_;
  const StaticFiles& static_files_;
};

}  // namespace vantage::mission::http
