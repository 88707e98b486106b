#include "vantage/rpc/status.hpp"

#include <stdexcept>

#include "vantage/rpc/retry.hpp"
#include "vantage/wire/codec.hpp"

namespace vantage {

grpc::Status StatusOf(const std::exception_ptr& error) {
  try {
    std::rethrow_exception(error);
  } catch (const CodecError& refused) {
    return {grpc::StatusCode::INVALID_ARGUMENT, refused.what()};
  } catch (const std::invalid_argument& refused) {
    return {grpc::StatusCode::INVALID_ARGUMENT, refused.what()};
  } catch (const std::domain_error& refused) {
    return {grpc::StatusCode::INVALID_ARGUMENT, refused.what()};
  } catch (const std::length_error& refused) {
    return {grpc::StatusCode::INVALID_ARGUMENT, refused.what()};
  } catch (const std::out_of_range& outside) {
    return {grpc::StatusCode::OUT_OF_RANGE, outside.what()};
  } catch (const ServiceUnavailable& unavailable) {
    return {grpc::StatusCode::UNAVAILABLE, unavailable.what()};
  } catch (const std::exception& failure) {
    return {grpc::StatusCode::INTERNAL, failure.what()};
  } catch (...) {
    return {grpc::StatusCode::UNKNOWN, "the handler threw something that is not a std::exception"};
  }
}

}  // namespace vantage
