// query_kernel.h — runs a test kernel that reads one query per invocation
// and writes one answer, as the GLSL-against-C++ twin tests do: bindings are
// `extra` buffers first, then the queries, then the answers; the push
// constants are a QueryPush (tests/shaders/query_push.h) of the query count
// and `texel_address`; workgroups of 64.
#pragma once

#include <span>
#include <string>
#include <vector>

#include <glm/glm.hpp>

#include "gpu/buffer.h"
#include "gpu/compute_pipeline.h"
#include "gpu/context.h"
#include "gpu/shader_registry.h"
#include "shaders/query_push.h"

namespace vkray::test {

template <typename Answer, typename Query>
std::vector<Answer> run_query_kernel(gpu::Context& ctx, const std::string& kernel,
                                     const std::vector<Query>& queries,
                                     std::vector<const gpu::Buffer*> extra = {},
                                     glm::uvec2 texel_address = glm::uvec2(0)) {
  gpu::Buffer in = gpu::Buffer::from_vector(ctx, kernel + " queries", queries);
  gpu::Buffer out(ctx, kernel + " answers", queries.size() * sizeof(Answer));
  gpu::ComputePipeline pipeline(ctx, {.name = kernel,
                                      .spirv = shader_spirv(kernel),
                                      .buffer_count = uint32_t(extra.size() + 2),
                                      .push_constant_size = sizeof(QueryPush)});
  extra.push_back(&in);
  extra.push_back(&out);
  pipeline.bind_buffers(std::span<const gpu::Buffer* const>(extra.data(), extra.size()));
  QueryPush push{uint32_t(queries.size()), 0, texel_address};
  ctx.submit_and_wait([&](VkCommandBuffer cmd) {
    pipeline.record_dispatch(cmd, push, uint32_t((queries.size() + 63) / 64), 1, 1);
  });
  return out.download_vector<Answer>();
}

} // namespace vkray::test
