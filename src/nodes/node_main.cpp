// main() of a per-AV node run alone (rosrun coopdrive <node>, av.launch nodelets:=false):
// the node's code is in libcoopdrive_nodelets (COOPDRIVE_NODE in its file, src/nodes/nodelet_of.hpp),
// the same the AV's nodelet manager loads. COOPDRIVE_NODE_NAME comes from CMakeLists.txt.
#define COOPDRIVE_CAT2(a, b) a##b
#define COOPDRIVE_CAT(a, b) COOPDRIVE_CAT2(a, b)
#define COOPDRIVE_NODE_MAIN COOPDRIVE_CAT(coopdrive_main_, COOPDRIVE_NODE_NAME)

extern "C" int COOPDRIVE_NODE_MAIN(int argc, char** argv);

int main(int argc, char** argv) { return COOPDRIVE_NODE_MAIN(argc, argv); }
