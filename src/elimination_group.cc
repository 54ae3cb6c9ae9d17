#include "elimination_group.h"

#include <algorithm>
#include <map>
#include <numeric>
#include <vector>

#include "program.h"

namespace proxnlp::internal {
namespace {

void SortUnique(std::vector<int>* values) {
  std::sort(values->begin(), values->end());
  values->erase(std::unique(values->begin(), values->end()), values->end());
}

}  // namespace

std::vector<bool> FindEliminationGroup(const BlockGraph& graph) {
  const int num_blocks = static_cast<int>(graph.block_sizes.size());
  // How many blocks have each size: the most common size goes first, since
  // in the problems Schur elimination is made for (points against cameras)
  // the many small blocks are the ones to eliminate.
  std::map<int, int> count_of_size;
  for (int size : graph.block_sizes) ++count_of_size[size];
  std::vector<int> order(num_blocks);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](int a, int b) {
    const int size_a = graph.block_sizes[a];
    const int size_b = graph.block_sizes[b];
    const int count_a = count_of_size[size_a];
    const int count_b = count_of_size[size_b];
    if (count_a != count_b) return count_a > count_b;
    if (size_a != size_b) return size_a < size_b;
    return graph.neighbors[a].size() < graph.neighbors[b].size();
  });
  std::vector<bool> eliminated(num_blocks, false);
  std::vector<bool> excluded(num_blocks, false);
  for (int block : order) {
    // A block without tangent dimension would only add bookkeeping.
    if (excluded[block] || graph.block_sizes[block] == 0) continue;
    eliminated[block] = true;
    for (int neighbor : graph.neighbors[block]) excluded[neighbor] = true;
  }
  return eliminated;
}

BlockGraph BlockGraphOfProgram(const Program& program) {
  BlockGraph graph;
  const int num_variables = static_cast<int>(program.variables.size());
  graph.block_sizes.resize(num_variables);
  for (int v = 0; v < num_variables; ++v) {
    graph.block_sizes[v] = program.variables[v].tangent_size;
  }
  graph.neighbors.resize(num_variables);
  std::vector<int> variables;
  auto connect = [&](const std::vector<FunctionBlock>& blocks) {
    for (const FunctionBlock& block : blocks) {
      variables.clear();
      for (const FunctionParameter& parameter : block.parameters) {
        if (parameter.variable >= 0) variables.push_back(parameter.variable);
      }
      for (int a : variables) {
        for (int b : variables) {
          if (a != b) graph.neighbors[a].push_back(b);
        }
      }
    }
  };
  connect(program.residual_blocks);
  connect(program.constraint_blocks);
  connect(program.objective_terms);
  for (std::vector<int>& neighbors : graph.neighbors) SortUnique(&neighbors);
  return graph;
}

BlockGraph BlockGraphOfPattern(int n, const std::vector<int>& column_starts,
                               const std::vector<int>& rows,
                               std::vector<int>* block_starts,
                               const std::vector<bool>* split) {
  // Each column's neighbours in the symmetric matrix, itself included.
  std::vector<int> counts(n, 0);
  for (int j = 0; j < n; ++j) {
    for (int p = column_starts[j]; p < column_starts[j + 1]; ++p) {
      ++counts[j];
      if (rows[p] != j) ++counts[rows[p]];
    }
  }
  std::vector<int> starts(n + 1, 0);
  for (int j = 0; j < n; ++j) starts[j + 1] = starts[j] + counts[j];
  std::vector<int> adjacency(starts[n]);
  std::vector<int> next(starts.begin(), starts.end() - 1);
  for (int j = 0; j < n; ++j) {
    for (int p = column_starts[j]; p < column_starts[j + 1]; ++p) {
      adjacency[next[j]++] = rows[p];
      if (rows[p] != j) adjacency[next[rows[p]]++] = j;
    }
  }
  for (int j = 0; j < n; ++j) {
    std::sort(adjacency.begin() + starts[j], adjacency.begin() + starts[j + 1]);
  }
  auto same_neighbors = [&](int a, int b) {
    return starts[a + 1] - starts[a] == starts[b + 1] - starts[b] &&
           std::equal(adjacency.begin() + starts[a],
                      adjacency.begin() + starts[a + 1],
                      adjacency.begin() + starts[b]);
  };

  block_starts->clear();
  std::vector<int> block_of(n);
  for (int j = 0; j < n; ++j) {
    if (j == 0 || !same_neighbors(j - 1, j) ||
        (split != nullptr && (*split)[j - 1] != (*split)[j])) {
      block_starts->push_back(j);
    }
    block_of[j] = static_cast<int>(block_starts->size()) - 1;
  }
  block_starts->push_back(n);

  BlockGraph graph;
  const int num_blocks = static_cast<int>(block_starts->size()) - 1;
  graph.block_sizes.resize(num_blocks);
  graph.neighbors.resize(num_blocks);
  for (int b = 0; b < num_blocks; ++b) {
    const int first = (*block_starts)[b];
    graph.block_sizes[b] = (*block_starts)[b + 1] - first;
    std::vector<int>& neighbors = graph.neighbors[b];
    for (int p = starts[first]; p < starts[first + 1]; ++p) {
      const int other = block_of[adjacency[p]];
      if (other != b && (neighbors.empty() || neighbors.back() != other)) {
        neighbors.push_back(other);
      }
    }
    // Sorted columns give sorted blocks, the runs being contiguous.
  }
  return graph;
}

int EliminableTangentSize(const Program& program) {
  const BlockGraph graph = BlockGraphOfProgram(program);
  const std::vector<bool> eliminated = FindEliminationGroup(graph);
  int size = 0;
  for (size_t b = 0; b < eliminated.size(); ++b) {
    if (eliminated[b]) size += graph.block_sizes[b];
  }
  return size;
}

}  // namespace proxnlp::internal
